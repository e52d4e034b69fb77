cmake_minimum_required(VERSION 3.25)
project(particula VERSION 0.1.0 DESCRIPTION "Particle methods for partial differential equations"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PARTICULA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PARTICULA_BUILD_BENCH "Build the Google Benchmark programs in bench/" OFF)
option(PARTICULA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Like SWIFT's and GROMACS's builds, particula is compiled for the CPU it is built on by default
# (the SPH pair loops are written to vectorise: AVX2/AVX-512 instead of SSE2).  OFF gives a
# binary for any x86-64.  The flag applies to every target, so that no inline function or
# template (the kernels, the cell list, the SPH engine) is compiled for two instruction sets.
option(PARTICULA_NATIVE "Compile for the host CPU (-march=native)" ON)
if(PARTICULA_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native PARTICULA_HAS_MARCH_NATIVE)
  if(PARTICULA_HAS_MARCH_NATIVE)
    add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-march=native>)
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(particula_install)
include(particula_module)

find_package(PkgConfig REQUIRED)
find_package(toml11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Threads REQUIRED)
# Distributed SPH runs across processes (MPI, docs/parallel.md): on when MPI is found.  Found
# after HDF5, so that the serial HDF5 library stays the one the writers link.
find_package(MPI COMPONENTS CXX QUIET)
option(PARTICULA_MPI "Distributed SPH runs with MPI (default: on when MPI is found)" ${MPI_CXX_FOUND})
if(PARTICULA_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "PARTICULA_MPI is ON but no MPI was found (install libopenmpi-dev)")
endif()

add_subdirectory(src)
add_subdirectory(apps/particula)

# The git revision, recorded in run.json and the snapshots, is read at every build, not at
# configure time: cmake/git_revision.cmake rewrites the one source that holds it only when the
# revision changed, so a new commit recompiles one file and relinks.
set(PARTICULA_GIT_REVISION_SOURCE "${PROJECT_BINARY_DIR}/generated/git_revision.cpp")
add_custom_target(particula_git_revision
  COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
          "-DOUTPUT=${PARTICULA_GIT_REVISION_SOURCE}" -P "${PROJECT_SOURCE_DIR}/cmake/git_revision.cmake"
  BYPRODUCTS "${PARTICULA_GIT_REVISION_SOURCE}"
  COMMENT "Reading the git revision" VERBATIM)
target_sources(particula_run PRIVATE "${PARTICULA_GIT_REVISION_SOURCE}")
add_dependencies(particula_run particula_git_revision)

# cmake --install: the program, its cases and plot scripts, the public headers, the module
# libraries and the CMake package (find_package(particula) gives particula::<module>).
particula_install_package()

if(PARTICULA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

# The Python package (after enable_testing, so that its pytest files are CTest tests).  The
# sanitizer preset leaves it out: its tests run in the release suite.
option(PARTICULA_PYTHON "Build the Python package" ON)
if(PARTICULA_PYTHON)
  add_subdirectory(python)
endif()

if(PARTICULA_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
