# SPDX-License-Identifier: MIT
# One Catch2 executable per module (tests/<module>/ mirrors src/<module>/), each test case registered
# with ctest. Test cases tagged [slow] are left out of the sanitizer build, which runs the rest, a module
# per ctest test, under the label `sanitize` (scripts/test runs the Release build's tests without it).
find_package(Catch2 2 REQUIRED)
include(Catch)

# With SEACABLE_UNITY_BUILD the test files of a module are compiled in batches too, as scripts/test does: a
# batch instantiates Catch2's and Eigen's templates once instead of once per file. So the helpers a test file
# keeps in its anonymous namespace must have names no other test file of its module uses; what several files
# share lives in a support header (tests/<module>/*_support.hpp, tests/support/). The precompiled header,
# shared by every test executable, saves the parsing of Catch2 and Eigen in either mode.
set(SEACABLE_TEST_PCH <catch2/catch.hpp> <Eigen/Dense> <algorithm> <cmath> <filesystem> <string> <vector>)
set(SEACABLE_TEST_PCH_OWNER "")

# The Catch2 runner and the reference numerics every test executable shares, each compiled once.
add_library(seacable_test_main OBJECT test_main.cpp support/dense_eigenvalues.cpp)
target_link_libraries(seacable_test_main PUBLIC Catch2::Catch2 Eigen3::Eigen)
seacable_target_options(seacable_test_main)
# Two heavy files that nothing else waits on: compiled side by side, not one after the other in a batch.
set_target_properties(seacable_test_main PROPERTIES UNITY_BUILD OFF)
# The runner is Catch2's whole implementation, about 25 s of CPU to optimise at -O2 for code that is a
# negligible share of any test's run time: unoptimised it compiles in a fraction of that (-O0 comes after
# the build type's -O2 or -O1 on the command line, and the last -O wins).
set_source_files_properties(test_main.cpp PROPERTIES COMPILE_OPTIONS -O0)

# scripts/test runs the unit test cases not tagged [slow] under the sanitizers only (label `sanitize`), so its
# Release build compiles just the test files that hold a [slow] case and registers just those cases: a
# quarter of the test code. Editing any test file re-runs the configuration, so a new tag is seen.
option(SEACABLE_SLOW_TESTS_ONLY "Build and register only the unit test cases tagged [slow]" OFF)

set(SEACABLE_TEST_DATA "${CMAKE_CURRENT_SOURCE_DIR}/data")
foreach(module IN ITEMS model io waves vessel cable winch frequency study envelope optimize cli)
  file(GLOB module_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/test_*.cpp")
  if(SEACABLE_SLOW_TESTS_ONLY AND NOT SEACABLE_SANITIZE)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${module_tests})
    set(slow_tests "")
    foreach(file IN LISTS module_tests)
      file(STRINGS "${file}" slow_tag REGEX "\\[slow\\]" LIMIT_COUNT 1)
      if(slow_tag)
        list(APPEND slow_tests "${file}")
      endif()
    endforeach()
    set(module_tests ${slow_tests})
  endif()
  if(NOT module_tests)
    continue()
  endif()
  set(target test_${module})
  add_executable(${target} ${module_tests} $<TARGET_OBJECTS:seacable_test_main>)
  target_link_libraries(${target} PRIVATE seacable Catch2::Catch2 tomlplusplus::tomlplusplus)
  target_include_directories(${target} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_include_directories(${target} SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
  target_link_libraries(${target} PRIVATE ${HDF5_C_LIBRARIES})
  target_compile_definitions(${target} PRIVATE
    SEACABLE_TEST_DATA="${SEACABLE_TEST_DATA}"
    SEACABLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SEACABLE_EXECUTABLE="$<TARGET_FILE:seacable_cli>"
    SEACABLE_MPIEXEC="$<$<BOOL:${SEACABLE_WITH_MPI}>:${MPIEXEC_EXECUTABLE}>")
  add_dependencies(${target} seacable_cli)
  seacable_target_options(${target})
  # GCC 12 raises false -Warray-bounds and -Wstringop-overflow bounds inside std::string's char_traits
  # copies of a short literal (https://gcc.gnu.org/bugzilla/show_bug.cgi?id=105329) once std::string comes
  # from the precompiled header: off for GCC 12's tests only, on for the library and other compilers.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-array-bounds -Wno-stringop-overflow)
  endif()
  # Every test executable has the same flags and definitions, so one precompiled header serves them all.
  if(SEACABLE_TEST_PCH_OWNER)
    target_precompile_headers(${target} REUSE_FROM ${SEACABLE_TEST_PCH_OWNER})
  else()
    target_precompile_headers(${target} PRIVATE ${SEACABLE_TEST_PCH})
    set(SEACABLE_TEST_PCH_OWNER ${target})
  endif()
  # The test cases not tagged [slow] are the ones the sanitizer build runs (label `sanitize` in both builds),
  # so scripts/test runs them there only, and in Release the rest (ctest -LE sanitize): no test twice.
  if(SEACABLE_SANITIZE)
    # One process per module runs all of its cases: a sanitized process takes about 0.15 s of CPU to start
    # (ASan's shadow memory, 53 shared libraries), a third of the stage's CPU over 260 processes of one case
    # each. Catch2 names a failing case; `test_<module> "<case name>"` runs it alone.
    add_test(NAME sanitize.${module} COMMAND ${target} "~[slow]")
    # The longest modules start first (ctest orders by COST when it has no timings yet): the file count
    # is the estimate.
    list(LENGTH module_tests files)
    set_tests_properties(sanitize.${module} PROPERTIES LABELS sanitize COST ${files})
  elseif(SEACABLE_SLOW_TESTS_ONLY)
    catch_discover_tests(${target} TEST_SPEC "[slow]" TEST_PREFIX "${module}." PROPERTIES LABELS ${module})
  else()
    catch_discover_tests(${target} TEST_SPEC "~[slow]" TEST_PREFIX "${module}." TEST_LIST ${target}_fast
                         PROPERTIES LABELS ${module})
    catch_discover_tests(${target} TEST_SPEC "[slow]" TEST_PREFIX "${module}." PROPERTIES LABELS ${module})
    # A second label cannot pass through catch_discover_tests' PROPERTIES (the list is split on the way),
    # so a ctest include read after the discovered tests' adds it.
    set(labels_file "${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake")
    file(WRITE "${labels_file}" "foreach(test IN LISTS ${target}_fast)\n"
                                "  set_tests_properties(\"\${test}\" PROPERTIES LABELS \"${module};sanitize\")\n"
                                "endforeach()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${labels_file}")
  endif()
endforeach()

# Every shipped study is validated and run by the program itself, as a user would (MFEM's habit: examples
# that are not run go stale). A run that fails exits non-zero.
file(GLOB shipped_studies CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/studies/*.toml")
foreach(study IN LISTS shipped_studies)
  get_filename_component(name "${study}" NAME_WE)
  add_test(NAME studies.validate.${name} COMMAND seacable_cli validate "${study}")
  set_tests_properties(studies.validate.${name} PROPERTIES LABELS "studies;sanitize")
  if(NOT SEACABLE_SANITIZE)
    add_test(NAME studies.simulate.${name}
             COMMAND seacable_cli simulate "${study}" -o "${CMAKE_CURRENT_BINARY_DIR}/study_${name}.h5")
    set_tests_properties(studies.simulate.${name} PROPERTIES LABELS studies)
    # A study file is also run as a study, the way scripts/quickstart runs the default one.
    file(READ "${study}" study_text)
    string(FIND "${study_text}" "\n[study]" study_table)
    if(study_table GREATER -1)
      add_test(NAME studies.run.${name}
               COMMAND seacable_cli run "${study}" -q --threads 2 -o "${CMAKE_CURRENT_BINARY_DIR}/run_${name}.h5")
      set_tests_properties(studies.run.${name} PROPERTIES LABELS studies)
    endif()
    # A study with an [optimize] is also optimised, and its results file read back by `info`.
    string(FIND "${study_text}" "\n[optimize]" optimize_table)
    if(optimize_table GREATER -1)
      set(optimize_file "${CMAKE_CURRENT_BINARY_DIR}/optimize_${name}.h5")
      add_test(NAME studies.optimize.${name}
               COMMAND seacable_cli optimize "${study}" -q --threads 2 -o "${optimize_file}")
      set_tests_properties(studies.optimize.${name} PROPERTIES LABELS studies FIXTURES_SETUP optimize_${name})
      add_test(NAME studies.optimize_info.${name} COMMAND seacable_cli info "${optimize_file}")
      set_tests_properties(studies.optimize_info.${name} PROPERTIES LABELS studies
                           FIXTURES_REQUIRED optimize_${name} PASS_REGULAR_EXPRESSION "best overall")
    endif()
    # A study with an [envelope] is also searched, and its results file read back by `info`.
    string(FIND "${study_text}" "\n[envelope]" envelope_table)
    if(envelope_table GREATER -1)
      set(envelope_file "${CMAKE_CURRENT_BINARY_DIR}/envelope_${name}.h5")
      add_test(NAME studies.envelope.${name}
               COMMAND seacable_cli envelope "${study}" -q --threads 2 -o "${envelope_file}")
      set_tests_properties(studies.envelope.${name} PROPERTIES LABELS studies FIXTURES_SETUP envelope_${name}
                           PASS_REGULAR_EXPRESSION "Tp s \\\\ heading deg")
      add_test(NAME studies.envelope_info.${name} COMMAND seacable_cli info "${envelope_file}")
      set_tests_properties(studies.envelope_info.${name} PROPERTIES LABELS studies
                           FIXTURES_REQUIRED envelope_${name} PASS_REGULAR_EXPRESSION "governing criterion")
    endif()
  endif()
endforeach()

# The Python analysis scripts read what the program writes (Debian's h5py lives under /usr/bin/python3).
set(analysis_file "${CMAKE_CURRENT_BINARY_DIR}/analysis_quickstart.h5")
add_test(NAME analysis.write_quickstart
         COMMAND seacable_cli info "${PROJECT_SOURCE_DIR}/studies/quickstart.toml" -o "${analysis_file}")
set_tests_properties(analysis.write_quickstart PROPERTIES FIXTURES_SETUP quickstart_h5 LABELS analysis)
add_test(NAME analysis.read_results
         COMMAND /usr/bin/python3 "${PROJECT_SOURCE_DIR}/analysis/read_results.py" "${analysis_file}")
set_tests_properties(analysis.read_results PROPERTIES FIXTURES_REQUIRED quickstart_h5 LABELS analysis
                     PASS_REGULAR_EXPRESSION "/model/lines: shape \\(1,\\)")

# The study analysis script reads a study's results file and cross-checks its case table with its runs.
set(analysis_study "${CMAKE_CURRENT_BINARY_DIR}/analysis_study.h5")
add_test(NAME analysis.write_study
         COMMAND seacable_cli run "${SEACABLE_TEST_DATA}/good/study_small.toml" -q --threads 2 -o "${analysis_study}")
set_tests_properties(analysis.write_study PROPERTIES FIXTURES_SETUP study_h5 LABELS analysis)
add_test(NAME analysis.study_cases
         COMMAND /usr/bin/python3 "${PROJECT_SOURCE_DIR}/analysis/study_cases.py" "${analysis_study}")
set_tests_properties(analysis.study_cases PROPERTIES FIXTURES_REQUIRED study_h5 LABELS analysis
                     PASS_REGULAR_EXPRESSION "small: 4 cases x 6 realisations")

# Any study's plots, from the small study's results file: written and not blank.
set(study_plots "${CMAKE_CURRENT_BINARY_DIR}/study_plots")
add_test(NAME analysis.plot_study
         COMMAND /usr/bin/python3 "${PROJECT_SOURCE_DIR}/analysis/plot_study.py" "${analysis_study}" -o "${study_plots}")
set_tests_properties(analysis.plot_study PROPERTIES FIXTURES_REQUIRED study_h5 FIXTURES_SETUP study_plots
                     LABELS analysis PASS_REGULAR_EXPRESSION "series_run3.png")
add_test(NAME analysis.plot_study_not_blank
         COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/envelope/check_images.py"
                 "${study_plots}/cases_top_tension_max.png" "${study_plots}/gumbel_case0_top_tension_max.png"
                 "${study_plots}/series_run3.png")
set_tests_properties(analysis.plot_study_not_blank PROPERTIES FIXTURES_REQUIRED study_plots LABELS analysis
                     PASS_REGULAR_EXPRESSION "images: ok")

# The optimisation plots, drawn from the shipped compensator optimisation's results file: not blank.
if(NOT SEACABLE_SANITIZE)
  set(optimize_plots "${CMAKE_CURRENT_BINARY_DIR}/optimize_plots")
  add_test(NAME analysis.plot_optimization
           COMMAND /usr/bin/python3 "${PROJECT_SOURCE_DIR}/analysis/plot_optimization.py"
                   "${CMAKE_CURRENT_BINARY_DIR}/optimize_optimize_compensator.h5" -o "${optimize_plots}")
  set_tests_properties(analysis.plot_optimization PROPERTIES LABELS analysis
                       FIXTURES_REQUIRED optimize_optimize_compensator FIXTURES_SETUP optimize_plots
                       PASS_REGULAR_EXPRESSION "points.png")
  add_test(NAME analysis.plot_optimization_not_blank
           COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/envelope/check_images.py"
                   "${optimize_plots}/history.png" "${optimize_plots}/points.png")
  set_tests_properties(analysis.plot_optimization_not_blank PROPERTIES FIXTURES_REQUIRED optimize_plots
                       LABELS analysis PASS_REGULAR_EXPRESSION "images: ok")
endif()

# The envelope plots, drawn from the shipped envelope study's results file, are written and not blank (the
# limits with their forecast limits, the polar charts, and the weather windows by month of its hindcast).
if(NOT SEACABLE_SANITIZE)
  set(envelope_plots "${CMAKE_CURRENT_BINARY_DIR}/envelope_plots")
  add_test(NAME analysis.plot_envelope
           COMMAND /usr/bin/python3 "${PROJECT_SOURCE_DIR}/analysis/plot_envelope.py"
                   "${CMAKE_CURRENT_BINARY_DIR}/envelope_envelope_lift.h5" -o "${envelope_plots}")
  set_tests_properties(analysis.plot_envelope PROPERTIES LABELS analysis FIXTURES_REQUIRED envelope_envelope_lift
                       FIXTURES_SETUP envelope_plots PASS_REGULAR_EXPRESSION "windows_by_month.png")
  add_test(NAME analysis.plot_envelope_not_blank
           COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/envelope/check_images.py"
                   "${envelope_plots}/limits_design0.png" "${envelope_plots}/limits_design1.png"
                   "${envelope_plots}/polar_tp7.png" "${envelope_plots}/polar_tp10.png"
                   "${envelope_plots}/windows_by_month.png")
  set_tests_properties(analysis.plot_envelope_not_blank PROPERTIES LABELS analysis FIXTURES_REQUIRED envelope_plots
                       PASS_REGULAR_EXPRESSION "images: ok")
endif()

# The batch templates are valid bash everywhere, and run under a real one-node Slurm where one can be set up
# (root, Debian's slurm-wlm: tests/slurm/slurm_cluster.sh installs and starts it, and stops what it started).
# Elsewhere that test is reported as skipped, with the reason in its output.
file(GLOB slurm_templates CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/slurm/*.sbatch")
foreach(template IN LISTS slurm_templates)
  get_filename_component(name "${template}" NAME_WE)
  add_test(NAME slurm.syntax.${name} COMMAND bash -n "${template}")
  set_tests_properties(slurm.syntax.${name} PROPERTIES LABELS "slurm;sanitize")
endforeach()
if(NOT SEACABLE_SANITIZE)
  add_test(NAME slurm.templates_on_a_one_node_cluster
           COMMAND bash "${PROJECT_SOURCE_DIR}/tests/slurm/slurm_cluster.sh" $<TARGET_FILE:seacable_cli>
                   "${PROJECT_SOURCE_DIR}")
  # Mostly waiting (for slurmctld's 30 s time-limit check, for jobs): a high COST starts it first, so the
  # other tests run beside it instead of after it.
  set_tests_properties(slurm.templates_on_a_one_node_cluster PROPERTIES LABELS slurm SKIP_RETURN_CODE 77
                       TIMEOUT 900 COST 10000)
endif()

# The batch API on several ranks: rows in order and identical on every rank (a program, not Catch2,
# because it must run under mpirun; Open MPI needs the two variables to run as root, as CI does).
if(SEACABLE_WITH_MPI AND NOT SEACABLE_SANITIZE)
  add_executable(mpi_submit_check study/mpi_submit_check.cpp)
  target_link_libraries(mpi_submit_check PRIVATE seacable MPI::MPI_CXX)
  seacable_target_options(mpi_submit_check)
  add_test(NAME study.mpi_submit_on_3_ranks
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 3 --oversubscribe $<TARGET_FILE:mpi_submit_check>)
  set_tests_properties(study.mpi_submit_on_3_ranks PROPERTIES LABELS study
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
                       PASS_REGULAR_EXPRESSION "2 batches of 97 runs: ok")
  # The envelope search on 2 and 3 ranks: the same answer as one process, the analytic limits.
  add_executable(mpi_envelope_check envelope/mpi_envelope_check.cpp)
  target_link_libraries(mpi_envelope_check PRIVATE seacable MPI::MPI_CXX)
  seacable_target_options(mpi_envelope_check)
  foreach(layout IN ITEMS 2x1 2x2 3x1)
    string(REPLACE "x" ";" parts "${layout}")
    list(GET parts 0 ranks)
    list(GET parts 1 threads)
    add_test(NAME envelope.mpi_search_on_${ranks}_ranks_x_${threads}_threads
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} --oversubscribe
                     $<TARGET_FILE:mpi_envelope_check> ${threads})
    set_tests_properties(envelope.mpi_search_on_${ranks}_ranks_x_${threads}_threads PROPERTIES LABELS envelope
                         ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
                         PASS_REGULAR_EXPRESSION
                         "mpi_envelope_check: ${ranks} ranks x ${threads} threads, 12 cells, .*: ok")
  endforeach()
  # A screened search of a real lift on 2 ranks x 2 threads: the same runs, analyses and figures as one
  # process with one thread.
  add_executable(mpi_screen_check envelope/mpi_screen_check.cpp)
  target_link_libraries(mpi_screen_check PRIVATE seacable MPI::MPI_CXX)
  target_compile_definitions(mpi_screen_check PRIVATE SEACABLE_TEST_DATA="${SEACABLE_TEST_DATA}")
  seacable_target_options(mpi_screen_check)
  add_test(NAME envelope.mpi_screen_on_2_ranks_x_2_threads
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe $<TARGET_FILE:mpi_screen_check> 2)
  set_tests_properties(envelope.mpi_screen_on_2_ranks_x_2_threads PROPERTIES LABELS envelope
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
                       PASS_REGULAR_EXPRESSION "mpi_screen_check: 2 ranks x 2 threads, .*: ok")
  # The optimiser: the same history on 1 x 1, 1 x 2, 2 x 1 and 3 x 1 as one process with one thread.
  add_executable(mpi_optimize_check optimize/mpi_optimize_check.cpp)
  target_link_libraries(mpi_optimize_check PRIVATE seacable MPI::MPI_CXX)
  seacable_target_options(mpi_optimize_check)
  foreach(layout IN ITEMS 1x1 1x2 2x1 3x1)
    string(REPLACE "x" ";" parts "${layout}")
    list(GET parts 0 ranks)
    list(GET parts 1 threads)
    add_test(NAME optimize.mpi_history_on_${ranks}_ranks_x_${threads}_threads
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} --oversubscribe
                     $<TARGET_FILE:mpi_optimize_check> ${threads})
    set_tests_properties(optimize.mpi_history_on_${ranks}_ranks_x_${threads}_threads PROPERTIES LABELS optimize
                         ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
                         PASS_REGULAR_EXPRESSION "mpi_optimize_check: ${ranks} ranks x ${threads} threads, .*: ok")
  endforeach()
endif()

# Natural modes of the quickstart model: `seacable modes` writes them, `info` reads them back, and
# analysis/plot_modes.py draws them (not blank).
if(NOT SEACABLE_SANITIZE)
  set(modes_file "${CMAKE_CURRENT_BINARY_DIR}/modes_quickstart.h5")
  add_test(NAME analysis.write_modes
           COMMAND seacable_cli modes "${PROJECT_SOURCE_DIR}/studies/quickstart.toml" -n 12 -o "${modes_file}")
  set_tests_properties(analysis.write_modes PROPERTIES FIXTURES_SETUP modes_h5 LABELS analysis
                       PASS_REGULAR_EXPRESSION "25 free nodes, 12 modes")
  add_test(NAME analysis.modes_info COMMAND seacable_cli info "${modes_file}")
  set_tests_properties(analysis.modes_info PROPERTIES FIXTURES_REQUIRED modes_h5 LABELS analysis
                       PASS_REGULAR_EXPRESSION "12 natural modes of 25 free nodes")
  set(modes_plots "${CMAKE_CURRENT_BINARY_DIR}/modes_plots")
  add_test(NAME analysis.plot_modes
           COMMAND /usr/bin/python3 "${PROJECT_SOURCE_DIR}/analysis/plot_modes.py" "${modes_file}" -o "${modes_plots}")
  set_tests_properties(analysis.plot_modes PROPERTIES FIXTURES_REQUIRED modes_h5 FIXTURES_SETUP modes_plots
                       LABELS analysis PASS_REGULAR_EXPRESSION "mode_frequencies.png")
  add_test(NAME analysis.plot_modes_not_blank
           COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/envelope/check_images.py"
                   "${modes_plots}/mode_shapes.png" "${modes_plots}/mode_frequencies.png")
  set_tests_properties(analysis.plot_modes_not_blank PROPERTIES FIXTURES_REQUIRED modes_plots LABELS analysis
                       PASS_REGULAR_EXPRESSION "images: ok")
endif()
