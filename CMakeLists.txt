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
