# cmake --install into a temporary prefix, and a project outside the tree built against it.
add_test(NAME install.consumer
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh" "${PROJECT_BINARY_DIR}"
                 "${CMAKE_COMMAND}" "${CMAKE_CXX_COMPILER}" "${CMAKE_GENERATOR}")
set_tests_properties(install.consumer PROPERTIES LABELS unit TIMEOUT 120)
