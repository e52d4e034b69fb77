file(GLOB app_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(particula ${app_sources})
target_link_libraries(particula PRIVATE particula::run CLI11::CLI11 fmt::fmt)
particula_target_options(particula)
# The program sits at the top of the build tree, where the README's commands expect it.
set_target_properties(particula PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
# bin/ and share/particula/ side by side: run::cases_dir() and run::python_dir() look for the
# installed files there (<prefix>/bin/particula -> <prefix>/share/particula/...) first.
install(TARGETS particula RUNTIME DESTINATION bin)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/cases/" DESTINATION share/particula/cases)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/python/" DESTINATION share/particula/python
        PATTERN "bindings" EXCLUDE PATTERN "particula" EXCLUDE PATTERN "tests" EXCLUDE
        PATTERN "CMakeLists.txt" EXCLUDE)
