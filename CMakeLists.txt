cmake_minimum_required(VERSION 3.25)
project(iac VERSION 0.1.0 LANGUAGES CXX)

# C++17: Simbody 3.7's headers do not compile under C++20.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# -DIAC_FUZZ=ON: the libFuzzer programs of tests/fuzz (clang only; the sanitized build of
# scripts/sanitized-build.sh, ./build-asan). Every target of that build is built with
# AddressSanitizer and UndefinedBehaviorSanitizer, stopping at the first report; libFuzzer's
# coverage instrumentation goes only into the code the fuzz targets explore
# (tests/fuzz/coverage-allowlist.txt).
option(IAC_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)
if(IAC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "IAC_FUZZ needs clang (libFuzzer), got ${CMAKE_CXX_COMPILER_ID}: "
                        "configure with -DCMAKE_CXX_COMPILER=clang++ (see scripts/fuzz.sh)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer
                      -fsanitize-coverage-allowlist=${PROJECT_SOURCE_DIR}/tests/fuzz/coverage-allowlist.txt)
  add_link_options(-fsanitize=address,undefined)
endif()
# The sanitizer and fuzzing builds leave out what runs no test: the benchmark programs
# (bench_experiments stays: its --check is a test).
option(IAC_BUILD_BENCHMARKS "Build the timing-only benchmark programs of benchmarks/" ON)
option(IAC_BUILD_EXAMPLES "Build the example programs of examples/ and their tests" ON)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)                 # graph and odeint are header-only here
find_package(Simbody CONFIG REQUIRED)
find_package(urdfdom REQUIRED)                   # Debian liburdfdom-dev 3.0 (parses with tinyxml 1)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(CLI11 CONFIG QUIET)
find_package(yaml-cpp 0.7 CONFIG REQUIRED)     # scenario files; the imported target is yaml-cpp
find_package(mujoco 2.2 CONFIG REQUIRED)       # Debian libmujoco-dev 2.2.2; the target is mujoco::mujoco
find_package(Threads REQUIRED)                 # LogObserverThread (the summary and the CSV)

# Debian's Simbody was built without NDEBUG and StateImpl.h changes layout under NDEBUG:
# the targets whose sources include Simbody's headers (iac_plant, and the benchmarks that
# time bare Simbody) are compiled with -UNDEBUG, PRIVATE, and only they: everything else,
# the framework's and the blocks' hot loops among them, keeps NDEBUG (Eigen without
# assertions) in Release. No public header of plant/ includes Simbody (simbody_system.h and
# simbody_task.h are plant/'s internals).
function(iac_uses_simbody target)
  target_link_libraries(${target} PRIVATE SimTKsimbody SimTKmath SimTKcommon)
  target_compile_options(${target} PRIVATE -UNDEBUG)
endfunction()

# Debian's mujoco 2.2.2 target lists /usr/include/libqhull_r/ (from libqhull-dev, which its
# headers do not need and which may be absent): keep only the include directories that exist.
get_target_property(mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(mujoco_existing_includes)
foreach(directory IN LISTS mujoco_includes)
  if(EXISTS ${directory})
    list(APPEND mujoco_existing_includes ${directory})
  endif()
endforeach()
set_property(TARGET mujoco::mujoco PROPERTY INTERFACE_INCLUDE_DIRECTORIES ${mujoco_existing_includes})

# Warnings on, for our own targets only.
add_library(iac_warnings INTERFACE)
target_compile_options(iac_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                              -Wnon-virtual-dtor -Wno-deprecated-copy)

# Precompiled headers: Eigen and the standard library are most of what a source file here
# parses (with GCC 12, `#include <Eigen/Core>` alone takes 2 s; GoogleTest and GoogleMock
# together 3 s), so each target compiles them once (target_precompile_headers). Every file
# keeps its own includes; the precompiled header only makes them cheap.
set(IAC_STANDARD_HEADERS <algorithm> <functional> <memory> <string> <vector>)
set(IAC_PRECOMPILED_HEADERS <Eigen/Core> <Eigen/Geometry> ${IAC_STANDARD_HEADERS})

# A test program: its precompiled header (GoogleTest, GoogleMock, the standard library and,
# unless WITHOUT_EIGEN, Eigen), and in Release -O1 for its own code (what the tests call, the
# libraries, keeps -O3; the tests' own code is not what the benchmarks time, and -O1
# compiles it in three quarters of the time).
function(iac_test_program target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "WITHOUT_EIGEN" "" "")
  set(headers <gmock/gmock.h> <gtest/gtest.h> ${IAC_STANDARD_HEADERS} <cmath> <filesystem>
              <fstream> <sstream> <stdexcept>)
  if(NOT arg_WITHOUT_EIGEN)
    list(PREPEND headers <Eigen/Dense> <Eigen/Geometry>)
  endif()
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O1>)
  target_precompile_headers(${target} PRIVATE ${headers})
endfunction()

# In a unity build (-DCMAKE_UNITY_BUILD=ON, what scripts/build.sh and the sanitized build
# use: about half the compile time) a translation unit is a batch of source files, so the
# coverage allowlist's src: lines would not match it: with -DIAC_FUZZ=ON the files they name
# are compiled alone.
function(iac_compile_fuzzed_sources_alone)
  file(STRINGS ${PROJECT_SOURCE_DIR}/tests/fuzz/coverage-allowlist.txt lines REGEX "^src:")
  foreach(source IN LISTS ARGN)
    foreach(line IN LISTS lines)
      string(REGEX REPLACE "^src:" "" pattern "${line}")
      string(REPLACE "." "\\." pattern "${pattern}")
      string(REPLACE "*" ".*" pattern "${pattern}")
      if(source MATCHES "^${pattern}$")
        set_source_files_properties(${source} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
      endif()
    endforeach()
  endforeach()
endfunction()

# Sources are collected per folder; adding a block is adding its .h/.cc pair.
function(iac_library name folder)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${folder}/*.cc)
  if(IAC_FUZZ)
    iac_compile_fuzzed_sources_alone(${sources})
  endif()
  add_library(${name} ${sources})
  target_precompile_headers(${name} PRIVATE ${IAC_PRECOMPILED_HEADERS})
  add_library(iac::${name} ALIAS ${name})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/iac>)
  target_link_libraries(${name} PRIVATE $<BUILD_INTERFACE:iac_warnings>)
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${name})
endfunction()

# Each layer is a library built from its folder: framework <- plant <- blocks <- diagrams.
foreach(layer framework plant blocks diagrams)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

enable_testing()
add_subdirectory(tests)
add_subdirectory(benchmarks)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
if(IAC_BUILD_EXAMPLES AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/examples/CMakeLists.txt)
  add_subdirectory(examples)
endif()

# ---- Install and package: headers under include/iac/, the layer libraries, the iac
# program, its plot scripts, and a CMake package so that a user's project does
# find_package(iac) and links iac::iac_framework, iac::iac_plant, iac::iac_blocks,
# iac::iac_diagrams (see examples/consumer).
# The engines' own headers are internal to plant/ (its sources alone include them) and are not
# installed: a user reaches Simbody and MuJoCo only through the plants and models.
set(iac_internal_patterns)
foreach(header simbody_system.h simbody_task.h mujoco_load.h mujoco_task.h)
  list(APPEND iac_internal_patterns PATTERN ${header} EXCLUDE)
endforeach()
set(iac_install_libraries)
foreach(layer framework plant blocks diagrams)
  if(TARGET iac_${layer})
    list(APPEND iac_install_libraries iac_${layer})
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/${layer}/
            DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/iac/${layer}
            FILES_MATCHING PATTERN "*.h" ${iac_internal_patterns})
  endif()
endforeach()
install(TARGETS ${iac_install_libraries} EXPORT iacTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET iac)
  install(TARGETS iac EXPORT iacTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
set(IAC_INSTALL_PLOT_DIR ${CMAKE_INSTALL_DATADIR}/iac/plot)  # iac plot looks in ../share/iac/plot
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scripts/plot/ DESTINATION ${IAC_INSTALL_PLOT_DIR}
        FILES_MATCHING PATTERN "*.gp")
# AnimationPage::DefaultPlayerDir looks in <prefix>/share/iac/animate.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scripts/animate/ DESTINATION ${CMAKE_INSTALL_DATADIR}/iac/animate)
# diagrams/scenario/shipped_scenarios.h looks in <prefix>/share/iac/scenarios.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/iac/scenarios
        FILES_MATCHING PATTERN "*.yaml")
# plant/urdf/shipped_robots.h's RobotFile looks in <prefix>/share/iac/robots.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/robots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/iac/robots
        FILES_MATCHING PATTERN "*.urdf" PATTERN "LICENSE*")

set(IAC_INSTALL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/iac)
install(EXPORT iacTargets NAMESPACE iac:: DESTINATION ${IAC_INSTALL_CMAKE_DIR})
configure_package_config_file(cmake/iacConfig.cmake.in ${PROJECT_BINARY_DIR}/iacConfig.cmake
                              INSTALL_DESTINATION ${IAC_INSTALL_CMAKE_DIR}
                              PATH_VARS IAC_INSTALL_PLOT_DIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/iacConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/iacConfig.cmake ${PROJECT_BINARY_DIR}/iacConfigVersion.cmake
        DESTINATION ${IAC_INSTALL_CMAKE_DIR})
