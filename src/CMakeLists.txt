# SPDX-License-Identifier: MIT
# One library target, seacable, that the CLI, the tests and the benchmarks link.
# Sources are collected per module folder so that adding a file to a module needs no edit here.
set(SEACABLE_MODULES model io waves vessel cable winch frequency study envelope optimize)
set(seacable_sources "")
foreach(module IN LISTS SEACABLE_MODULES)
  file(GLOB_RECURSE module_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp")
  list(APPEND seacable_sources ${module_sources})
endforeach()

# The build identity (version, git describe) is regenerated on every build, written only when it changes.
set(build_info_cpp "${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.cpp")
add_custom_target(seacable_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${build_info_cpp}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/WriteBuildInfo.cmake
  BYPRODUCTS ${build_info_cpp}
  COMMENT "Recording seacable version and git describe")

add_library(seacable ${seacable_sources} ${build_info_cpp})
add_library(seacable::seacable ALIAS seacable)
add_dependencies(seacable seacable_build_info)
target_include_directories(seacable PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_include_directories(seacable SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(seacable PRIVATE ${HDF5_C_DEFINITIONS}
                           $<$<BOOL:${SEACABLE_WITH_MPI}>:SEACABLE_WITH_MPI=1>)
target_link_libraries(seacable
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX
  PRIVATE tomlplusplus::tomlplusplus ${HDF5_C_LIBRARIES} NLopt::nlopt_cxx PkgConfig::FFTW3
          seacable_random123 Boost::headers $<$<BOOL:${SEACABLE_WITH_MPI}>:MPI::MPI_CXX>)
seacable_target_options(seacable)
# The frequency domain's complex arithmetic without std::complex's NaN recovery (C99 Annex G: a product
# that comes out NaN is redone by __muldc3 to find infinities): a compare and branch per product where
# nothing is infinite unless singular, which the solver reports. Products of finite operands are the same
# bit for bit. A complex division (the 3x3 pivots' inverses and the sparse LU of the block path; the scalar
# chains divide by reals only) also loses __divdc3's scaling, which only matters for operands beyond about
# 1e154, and rounds differently in the last bit. Kept out of unity batches so the option stays on these
# files alone.
set_source_files_properties(
  ${CMAKE_CURRENT_SOURCE_DIR}/frequency/complex_block_solver.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/frequency/harmonic_response.cpp
  PROPERTIES COMPILE_OPTIONS -fcx-limited-range SKIP_UNITY_BUILD_INCLUSION ON)

file(GLOB cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
add_executable(seacable_cli ${cli_sources})
set_target_properties(seacable_cli PROPERTIES OUTPUT_NAME seacable RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(seacable_cli PRIVATE seacable CLI11::CLI11)
seacable_target_options(seacable_cli)
