# SPDX-License-Identifier: MIT
# seacable: parallel Monte Carlo and parametric study engine for marine cables.
cmake_minimum_required(VERSION 3.25)
project(seacable VERSION 0.1.0 DESCRIPTION "Monte Carlo and parametric studies of marine cables"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Options are prefixed and tests are on only when seacable is the top-level project (the fmt habit).
string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" SEACABLE_TOP_LEVEL)
option(SEACABLE_WERROR "Treat warnings as errors" ON)
option(SEACABLE_BUILD_TESTS "Build the Catch2 test suite" ${SEACABLE_TOP_LEVEL})
option(SEACABLE_BUILD_BENCH "Build the benchmark programs" ${SEACABLE_TOP_LEVEL})
option(SEACABLE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Unity builds compile the library's and the program's sources in batches, parsing Eigen, toml++ and CLI11
# and instantiating the shared templates once per batch instead of once per file (the three input schemas:
# 31 s in one batch against 47 s apart): scripts/test turns it on to keep a clean build within CI's budget;
# incremental work is quicker without it (one edit recompiles a whole batch). The tests are not batched
# (tests/CMakeLists.txt says why) but share a precompiled header.
option(SEACABLE_UNITY_BUILD "Compile the library and the program in batches (faster clean builds)" OFF)
set(CMAKE_UNITY_BUILD ${SEACABLE_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)

# LLVM's lld links the sanitized test executables in a third of the CPU time of GNU ld (test_cable: 1.1 s
# against 2.9 s), and a clean build links about forty programs; GNU ld stays where lld is missing.
option(SEACABLE_USE_LLD "Link with lld when the compiler can" ON)
if(SEACABLE_USE_LLD)
  include(CheckLinkerFlag)
  check_linker_flag(CXX -fuse-ld=lld SEACABLE_HAVE_LLD)
  if(SEACABLE_HAVE_LLD)
    add_link_options(-fuse-ld=lld)
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(SeacableDependencies)
include(SeacableWarnings)

add_subdirectory(src)
if(SEACABLE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SEACABLE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
