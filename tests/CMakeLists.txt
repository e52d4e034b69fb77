# tests/<label>/<module>/: every directory with a CMakeLists.txt holds one module's tests,
# labelled unit, verification or slow for ctest -L.
particula_add_test_pch()
foreach(label unit verification slow)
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
