# The Python package particula: the extension module particula._particula (pybind11) and the
# pure-Python files of python/particula/, laid out in ${PROJECT_BINARY_DIR}/python/particula so
# that PYTHONPATH=build/release/python imports it from the build tree.  Debian's interpreter
# (/usr/bin/python3) is the one with numpy, h5py and yt, so it is preferred.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

set(package_dir "${PROJECT_BINARY_DIR}/python/particula")
file(GLOB binding_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bindings/*.cpp")
# NO_EXTRAS: no link-time optimisation (the libraries are not built for it either).
pybind11_add_module(particula_python MODULE NO_EXTRAS ${binding_sources})
set_target_properties(particula_python PROPERTIES OUTPUT_NAME _particula
                      LIBRARY_OUTPUT_DIRECTORY "${package_dir}")
target_link_libraries(particula_python PRIVATE particula::run particula::exact
                      particula::kernels particula::io particula::sph)
particula_target_options(particula_python)

# The pure-Python part, copied beside the extension (again whenever a file changes).
file(GLOB package_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/particula/*.py")
foreach(source ${package_sources})
  get_filename_component(name "${source}" NAME)
  configure_file("${source}" "${package_dir}/${name}" COPYONLY)
endforeach()

# cmake --install: into the interpreter's packages below the prefix (Debian's layout,
# lib/python3.X/dist-packages, which /usr and /usr/local both have on sys.path).
set(PARTICULA_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where cmake --install puts the particula package, relative to the prefix")
install(TARGETS particula_python LIBRARY DESTINATION "${PARTICULA_PYTHON_INSTALL_DIR}/particula")
install(FILES ${package_sources} DESTINATION "${PARTICULA_PYTHON_INSTALL_DIR}/particula")

if(PARTICULA_BUILD_TESTS)
  # One CTest test per pytest file of python/tests and per script of examples/ (each checks its
  # own result; --quick: the smaller levels), so that they run side by side and stay short.
  set(python_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python;OMP_NUM_THREADS=1;PARTICULA_EXE=$<TARGET_FILE:particula>")
  file(GLOB python_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py")
  foreach(test_file ${python_tests})
    get_filename_component(stem "${test_file}" NAME_WE)
    string(REGEX REPLACE "^test_" "" label "${stem}")
    add_test(NAME python.${label}
             COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${test_file}"
             WORKING_DIRECTORY "${PROJECT_BINARY_DIR}")
    set_tests_properties(python.${label} PROPERTIES LABELS unit TIMEOUT 300
                         ENVIRONMENT "${python_env}")
  endforeach()
  file(GLOB examples CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/examples/[a-z]*.py")
  foreach(example ${examples})
    get_filename_component(stem "${example}" NAME_WE)
    add_test(NAME python.example.${stem} COMMAND "${Python3_EXECUTABLE}" "${example}" --quick
             WORKING_DIRECTORY "${PROJECT_BINARY_DIR}")
    set_tests_properties(python.example.${stem} PROPERTIES LABELS unit TIMEOUT 300
                         ENVIRONMENT "${python_env}")
  endforeach()
endif()
