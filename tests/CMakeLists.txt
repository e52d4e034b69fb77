# tests/<label>/<module>/: every directory with a CMakeLists.txt holds one module's tests,
# labelled unit, verification or slow for ctest -L.
# PARTICULA_TEST_LABELS: the labels whose test programs are built (the sanitizer preset builds
# only the unit tests).
set(PARTICULA_TEST_LABELS "unit;verification;slow" CACHE STRING "Test labels to build")
particula_add_test_pch()
foreach(label IN LISTS PARTICULA_TEST_LABELS)
  file(GLOB dirs LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/${label}/*")
  foreach(d ${dirs})
    if(IS_DIRECTORY "${d}" AND EXISTS "${d}/CMakeLists.txt")
      add_subdirectory("${d}")
    endif()
  endforeach()
endforeach()

add_subdirectory(cli)
if(PARTICULA_MPI)
  add_subdirectory(mpi)
endif()
add_subdirectory(install)
add_subdirectory(fuzz)
# The sources are formatted as .clang-format says.
add_test(NAME ci.format COMMAND bash "${PROJECT_SOURCE_DIR}/.ci/check_format" "${PROJECT_SOURCE_DIR}")
set_tests_properties(ci.format PROPERTIES LABELS unit TIMEOUT 120)
