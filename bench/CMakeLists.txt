# SPDX-License-Identifier: MIT
# Benchmark programs: each prints a table; performance is never asserted by a timed test.
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")
foreach(source IN LISTS bench_sources)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE seacable)
  target_compile_definitions(${name} PRIVATE SEACABLE_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  seacable_target_options(${name})
endforeach()
# bench_bending runs the shipped jumper studies.
target_compile_definitions(bench_bending PRIVATE SEACABLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
