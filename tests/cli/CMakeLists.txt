# End-to-end tests of the particula program, as a user runs it.
add_test(NAME cli.errors COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_errors.sh" $<TARGET_FILE:particula>)
add_test(NAME cli.main_job COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_main_job.sh" $<TARGET_FILE:particula>)
add_test(NAME cli.main_job_sod COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_main_job.sh" $<TARGET_FILE:particula>)
set_tests_properties(cli.main_job_sod PROPERTIES ENVIRONMENT PARTICULA_MAIN_CASE=sod)
add_test(NAME cli.plot_paths COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_plot_paths.sh" $<TARGET_FILE:particula>)
add_test(NAME cli.yt COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_yt.sh" $<TARGET_FILE:particula>)
add_test(NAME cli.threads COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_threads.sh" $<TARGET_FILE:particula>)
add_test(NAME cli.verify_exact COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_verify_exact.sh" $<TARGET_FILE:particula>)
add_test(NAME cli.keys COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_keys.sh" $<TARGET_FILE:particula>)
add_test(NAME cli.docs_keys COMMAND python3 "${CMAKE_CURRENT_SOURCE_DIR}/test_docs_keys.py"
         $<TARGET_FILE:particula> "${PROJECT_SOURCE_DIR}")
set_tests_properties(cli.errors cli.main_job cli.main_job_sod cli.plot_paths cli.yt cli.keys
                     cli.threads cli.docs_keys cli.verify_exact PROPERTIES LABELS unit TIMEOUT 300)
# One test per built-in case: its resolved case.toml reproduces the run bit for bit.
file(GLOB particula_cases CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/cases/*.toml")
foreach(case_file IN LISTS particula_cases)
    get_filename_component(case_name "${case_file}" NAME_WE)
    add_test(NAME cli.resolved_case.${case_name}
             COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_resolved_case.sh"
                     $<TARGET_FILE:particula> ${case_name})
    set_tests_properties(cli.resolved_case.${case_name} PROPERTIES LABELS unit TIMEOUT 120)
endforeach()
add_test(NAME cli.signals COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_signals.sh" $<TARGET_FILE:particula>)
set_tests_properties(cli.signals PROPERTIES LABELS unit TIMEOUT 300)
add_test(NAME cli.faults COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_faults.sh" $<TARGET_FILE:particula>)
set_tests_properties(cli.faults PROPERTIES LABELS unit TIMEOUT 300)
# Checkpoints and resume: kill -9 at 20 random moments per method family, each followed by
# `particula resume`, and the outputs compared with an uninterrupted run; 200 in the slow test.
set(particula_restart_families characteristics conservation_law finite_volume shallow_water
    shallow_water_mls sph_1d sph_2d)
foreach(family IN LISTS particula_restart_families)
    add_test(NAME cli.kill_resume.${family}
             COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_kill_resume.sh"
                     $<TARGET_FILE:particula> ${family} 20)
    set_tests_properties(cli.kill_resume.${family} PROPERTIES LABELS unit TIMEOUT 300)
    add_test(NAME cli.kill_resume_long.${family}
             COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_kill_resume.sh"
                     $<TARGET_FILE:particula> ${family} 200)
    set_tests_properties(cli.kill_resume_long.${family} PROPERTIES LABELS slow TIMEOUT 3000)
endforeach()
add_test(NAME cli.resume COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_resume.sh" $<TARGET_FILE:particula>)
set_tests_properties(cli.resume PROPERTIES LABELS unit TIMEOUT 300)
