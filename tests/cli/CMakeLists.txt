# End-to-end tests of the particula program, as a user runs it.
add_test(NAME cli.errors COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_errors.sh" $<TARGET_FILE:particula>)
add_test(NAME cli.main_job COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_main_job.sh" $<TARGET_FILE:particula>)
add_test(NAME cli.main_job_sod COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_main_job.sh" $<TARGET_FILE:particula>)
set_tests_properties(cli.main_job_sod PROPERTIES ENVIRONMENT PARTICULA_MAIN_CASE=sod)
add_test(NAME cli.plot_paths COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_plot_paths.sh" $<TARGET_FILE:particula>)
add_test(NAME cli.yt COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_yt.sh" $<TARGET_FILE:particula>)
add_test(NAME cli.threads COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_threads.sh" $<TARGET_FILE:particula>)
add_test(NAME cli.keys COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_keys.sh" $<TARGET_FILE:particula>)
add_test(NAME cli.docs_keys COMMAND python3 "${CMAKE_CURRENT_SOURCE_DIR}/test_docs_keys.py"
         $<TARGET_FILE:particula> "${PROJECT_SOURCE_DIR}")
set_tests_properties(cli.errors cli.main_job cli.main_job_sod cli.plot_paths cli.yt cli.keys
                     cli.threads cli.docs_keys PROPERTIES LABELS unit TIMEOUT 300)
