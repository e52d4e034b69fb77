# Helpers shared by every target: warnings, sanitizers, modules and tests.

function(particula_target_options target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wconversion -Wshadow>)
  if(PARTICULA_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# Precompiled headers: the standard and third-party headers that nearly every file includes are
# parsed once per library (and once for all the tests, PARTICULA_TEST_PCH_HEADERS) instead of
# once per file.  They change no code, only the build time.
option(PARTICULA_PCH "Precompile the common headers" ON)
set(PARTICULA_PCH_HEADERS <algorithm> <array> <cmath> <cstddef> <functional> <map> <memory>
    <optional> <string> <string_view> <vector> <fmt/format.h>)
set(PARTICULA_TEST_PCH_HEADERS ${PARTICULA_PCH_HEADERS} <gtest/gtest.h>)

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
    if(PARTICULA_PCH)
      target_precompile_headers(${target} PRIVATE ${PARTICULA_PCH_HEADERS})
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
      DISCOVERY_TIMEOUT 60)
  endforeach()
endfunction()
