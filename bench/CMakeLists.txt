# Benchmarks: not built by default (preset "bench" or -DPARTICULA_BUILD_BENCH=ON), never run by CI.
# Each bench_<name>.cpp is one Google Benchmark program; list it here with the modules it needs.
function(particula_add_bench name)
  cmake_parse_arguments(ARG "" "" "DEPENDS" ${ARGN})
  if(NOT EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp")
    return()
  endif()
  foreach(dep ${ARG_DEPENDS})
    if(NOT TARGET ${dep})
      message(STATUS "bench: ${name} skipped (${dep} is not built)")
      return()
    endif()
  endforeach()
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE PARTICULA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  particula_target_options(${name})
endfunction()

pkg_check_modules(MUPARSER IMPORTED_TARGET muparser)
if(MUPARSER_FOUND)
  particula_add_bench(bench_expression DEPENDS particula::expr PkgConfig::MUPARSER)
endif()
particula_add_bench(bench_neighbours DEPENDS particula::neighbours OpenMP::OpenMP_CXX)
particula_add_bench(bench_conservation_law DEPENDS particula::conservation_law particula::finite_volume particula::exact)
particula_add_bench(bench_mls DEPENDS particula::mls)
particula_add_bench(bench_shallow_water DEPENDS particula::shallow_water particula::exact)
# sqrt without errno: the finite-volume reference's structure-of-arrays loops vectorise.
if(TARGET bench_shallow_water)
  target_compile_options(bench_shallow_water PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno>)
endif()
particula_add_bench(bench_sph DEPENDS particula::sph_engine OpenMP::OpenMP_CXX)
particula_add_bench(bench_machine DEPENDS OpenMP::OpenMP_CXX)

# Partitioners side by side (the solver's Morton cut against Zoltan's RCB, RIB and HSFC): a
# plain program, built only where MPI and Zoltan (libtrilinos-zoltan-dev) are found.  The
# library is found directly: Debian's ZoltanConfig.cmake names Scotch's development libraries,
# which the Zoltan package does not install.
find_path(ZOLTAN_INCLUDE_DIR zoltan.h PATH_SUFFIXES trilinos)
find_library(ZOLTAN_LIBRARY trilinos_zoltan)
if(PARTICULA_MPI AND ZOLTAN_INCLUDE_DIR AND ZOLTAN_LIBRARY)
  add_executable(bench_partition bench_partition.cpp)
  target_include_directories(bench_partition PRIVATE ${ZOLTAN_INCLUDE_DIR}
                                                     ${PROJECT_SOURCE_DIR}/src/methods/sph)
  target_link_libraries(bench_partition PRIVATE ${ZOLTAN_LIBRARY} MPI::MPI_CXX hdf5::hdf5
                                                particula::core)
  particula_target_options(bench_partition)
else()
  message(STATUS "bench: bench_partition skipped (needs PARTICULA_MPI and Zoltan)")
endif()
