# End-to-end tests of the particula program, as a user runs it.
add_test(NAME cli.errors COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_errors.sh" $<TARGET_FILE:particula>)
add_test(NAME cli.main_job COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_main_job.sh" $<TARGET_FILE:particula>)
add_test(NAME cli.main_job_sod COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_main_job.sh" $<TARGET_FILE:particula>)
set_tests_properties(cli.main_job_sod PROPERTIES ENVIRONMENT PARTICULA_MAIN_CASE=sod)
add_test(NAME cli.plot_paths COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_plot_paths.sh" $<TARGET_FILE:particula>)
add_test(NAME cli.yt COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_yt.sh" $<TARGET_FILE:particula>)
set_tests_properties(cli.errors cli.main_job cli.main_job_sod cli.plot_paths cli.yt PROPERTIES LABELS unit TIMEOUT 300)
