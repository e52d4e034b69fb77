# Helpers shared by every target: warnings, sanitizers, modules and tests.

# PARTICULA_SANITIZE: AddressSanitizer and UndefinedBehaviorSanitizer; every report ends the
# program (-fno-sanitize-recover), so that a test cannot pass over one.
# PARTICULA_WERROR: every warning of the list below is an error (the sanitizer preset, which CI
# builds, turns it on).
option(PARTICULA_WERROR "Treat compiler warnings as errors" OFF)

function(particula_target_options target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wconversion -Wshadow>)
  if(PARTICULA_WERROR)
    target_compile_options(${target} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-Werror>)
    if(PARTICULA_SANITIZE)
      # GCC's -Wmaybe-uninitialized guesses from the optimised code, which the sanitizers'
      # instrumentation changes: under them it flags libstdc++'s own <regex> (std::function in
      # its NFA states).  It stays a warning there, not an error.
      target_compile_options(${target} PRIVATE
        $<$<COMPILE_LANGUAGE:CXX>:-Wno-error=maybe-uninitialized>)
    endif()
  endif()
  if(PARTICULA_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined
                           -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# Unity builds: the files of a module are compiled together, so that the headers they share are
# parsed once per module rather than once per file (the files stay one job each for the reader).
# A file that is heavy on its own (the SPH solvers) is marked SKIP_UNITY_BUILD_INCLUSION by its
# module, so that the two cores still compile the heavy files side by side.
option(PARTICULA_UNITY "Compile the files of each module together (unity build)" ON)

# Precompiled headers for the tests: the standard and third-party headers that every test
# includes are parsed once for all the tests (PARTICULA_TEST_PCH_HEADERS) instead of once per
# test.  They change no code, only the build time.
option(PARTICULA_PCH "Precompile the headers common to the tests" ON)
set(PARTICULA_TEST_PCH_HEADERS <algorithm> <array> <cmath> <cstddef> <functional> <map> <memory>
    <optional> <string> <string_view> <vector> <fmt/format.h> <gtest/gtest.h>)

# particula_add_module(NAME <module> [DIR <dir below src/>] DEPENDS <targets...>)
# One static library per module, built from every .cpp file in src/<dir>; its public
# headers are include/particula/<dir>/.  The target is particula_<module>, aliased
# particula::<module>, and installed and exported under that name (particula_install.cmake).
function(particula_add_module)
  cmake_parse_arguments(ARG "" "NAME;DIR" "DEPENDS" ${ARGN})
  if(NOT ARG_DIR)
    set(ARG_DIR ${ARG_NAME})
  endif()
  file(GLOB sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/src/${ARG_DIR}/*.cpp")
  set(target particula_${ARG_NAME})
  if(NOT sources)
    # A header-only module.
    add_library(${target} INTERFACE)
    set(scope INTERFACE)
  else()
    add_library(${target} STATIC ${sources})
    set(scope PUBLIC)
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    particula_target_options(${target})
    if(PARTICULA_UNITY)
      set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
    endif()
  endif()
  add_library(particula::${ARG_NAME} ALIAS ${target})
  target_link_libraries(${target} ${scope} ${ARG_DEPENDS})
  target_include_directories(${target} ${scope}
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${ARG_NAME})
  particula_install_module(${target})
endfunction()

# particula_add_test_pch(): the target whose precompiled headers every test reuses (same
# definitions and options as a test, so that the precompiled header is valid for all of them).
function(particula_add_test_pch)
  if(NOT PARTICULA_PCH)
    return()
  endif()
  set(anchor "${PROJECT_BINARY_DIR}/generated/test_pch.cpp")
  file(WRITE "${anchor}" "// The precompiled headers of the tests are built with this file.\n")
  add_library(particula_test_pch OBJECT "${anchor}")
  target_link_libraries(particula_test_pch PRIVATE particula::core GTest::gtest OpenMP::OpenMP_CXX)
  target_compile_definitions(particula_test_pch PRIVATE PARTICULA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  particula_target_options(particula_test_pch)
  target_precompile_headers(particula_test_pch PRIVATE ${PARTICULA_TEST_PCH_HEADERS})
endfunction()

# particula_add_tests(LABEL <label> DEPENDS <targets...>)
# Every .cpp file in the calling directory becomes one GoogleTest executable, named after
# its path below tests/, whose tests carry LABEL for ctest -L.
function(particula_add_tests)
  cmake_parse_arguments(ARG "" "LABEL;TIMEOUT" "DEPENDS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  file(GLOB files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
  file(RELATIVE_PATH rel "${PROJECT_SOURCE_DIR}/tests" "${CMAKE_CURRENT_SOURCE_DIR}")
  string(REPLACE "/" "_" prefix "${rel}")
  foreach(file ${files})
    get_filename_component(stem ${file} NAME_WE)
    set(target ${prefix}_${stem})
    add_executable(${target} ${file})
    # OpenMP for every test (many drive threaded code), so that all share one precompiled header.
    target_link_libraries(${target} PRIVATE ${ARG_DEPENDS} GTest::gtest_main OpenMP::OpenMP_CXX)
    target_compile_definitions(${target} PRIVATE
      PARTICULA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    particula_target_options(${target})
    if(PARTICULA_PCH)
      target_precompile_headers(${target} REUSE_FROM particula_test_pch)
    endif()
    gtest_discover_tests(${target}
      TEST_PREFIX "${prefix}."
      PROPERTIES LABELS ${ARG_LABEL} TIMEOUT ${ARG_TIMEOUT}
      DISCOVERY_TIMEOUT 60
      DISCOVERY_MODE PRE_TEST)
  endforeach()
endfunction()
