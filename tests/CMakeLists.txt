find_package(GTest REQUIRED)
include(GoogleTest)

# Tests read the shared benchmark data in place (../shared beside the clone; never copied).
set(MMGKIT_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "the shared/ folder")

add_executable(mmgkit_tests
  simulate/model_test.cc
  simulate/simulation_test.cc
  simulate/manoeuvres_test.cc
  simulate/hull_low_speed_test.cc
  simulate/engine_test.cc
  simulate/propeller_force_test.cc
  simulate/manoeuvre_analysis_test.cc
  simulate/imo_stopping_test.cc
  simulate/roll_force_test.cc
  simulate/pull_out_marin_test.cc
  simulate/roll_gm_test.cc
  simulate/twin_screw_test.cc
  simulate/restricted_waters_test.cc
  simulate/analysis_test.cc
  simulate/imo_test.cc
  simulate/spectra_test.cc
  simulate/environment_test.cc
  simulate/uncertainty_test.cc
  simulate/replay_test.cc
  simulate/scenario_session_test.cc
  database/ship_file_test.cc
  database/trial_log_test.cc
  database/frt_log_test.cc
  database/particulars_file_test.cc
  database/scenario_file_test.cc
  estimators/rudder_test.cc
  estimators/hull_test.cc
  estimators/resistance_test.cc
  estimators/wageningen_test.cc
  estimators/wind_test.cc
  estimators/shallow_water_test.cc
  estimators/roll_test.cc
  estimators/wave_drift_test.cc
  estimators/estimate_test.cc
  estimators/interaction_test.cc
  estimators/random_hulls_test.cc
  estimators/across_ships_test.cc
  identify/jacobian_test.cc
  identify/captive_test.cc
  identify/trials_test.cc
  apps/svg_plot_test.cc
  apps/cli_test.cc
  apps/validation_test.cc
  apps/batch_test.cc
  apps/poster_test.cc
  apps/serve_test.cc)
target_include_directories(mmgkit_tests PRIVATE ${PROJECT_SOURCE_DIR})  # "tests/test_data.h"
target_compile_definitions(mmgkit_tests PRIVATE
  MMGKIT_SHARED_DIR="${MMGKIT_SHARED_DIR}"
  MMGKIT_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  MMGKIT_BINARY="$<TARGET_FILE:mmgkit>")
target_link_libraries(mmgkit_tests PRIVATE mmgkit_cli mmgkit_app mmgkit::database mmgkit::simulate
  mmgkit::estimators mmgkit::identify GTest::gtest_main mmgkit_warnings)
add_dependencies(mmgkit_tests mmgkit)
gtest_discover_tests(mmgkit_tests DISCOVERY_TIMEOUT 60)

# An external project against the installed package (docs/api.md). Off in instrumented builds,
# whose static libraries an uninstrumented example cannot link.
option(MMGKIT_TEST_EXAMPLES "Test examples/ against an installed copy" ON)
if(MMGKIT_TEST_EXAMPLES)
  add_test(NAME Examples.StandardSetAgainstTheInstalledPackage
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/examples/build_example.sh ${PROJECT_BINARY_DIR}
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/example_install)
  set_tests_properties(Examples.StandardSetAgainstTheInstalledPackage PROPERTIES TIMEOUT 600)
endif()

# mmgkit batch end to end: interrupted and resumed, and over two MPI ranks where mpiexec was
# found (not in instrumented builds, where Open MPI's own allocations would be reported).
set(batch_mpiexec "")
if(MPIEXEC_EXECUTABLE AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(batch_mpiexec ${MPIEXEC_EXECUTABLE})
endif()
add_test(NAME Batch.InterruptedResumesAndMpiRanksGiveOneTable
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/batch_test.sh $<TARGET_FILE:mmgkit> ${batch_mpiexec})
set_tests_properties(Batch.InterruptedResumesAndMpiRanksGiveOneTable PROPERTIES TIMEOUT 300)

# The Python package's tests (tests/python, pytest) as one test, against the build tree's
# package and command line; shared-data tests skip themselves without ../shared.
if(TARGET _mmgkit)
  add_test(NAME python_tests
    COMMAND ${MMGKIT_PYTHON} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(python_tests PROPERTIES TIMEOUT 300 ENVIRONMENT
    "PYTHONPATH=${MMGKIT_PYTHON_BUILD_DIR};PYTHONDONTWRITEBYTECODE=1;MMGKIT_BINARY=$<TARGET_FILE:mmgkit>;MMGKIT_SHARED_DIR=${MMGKIT_SHARED_DIR}")
endif()

# The pages in headless Chromium (tests/browser, docs/testing.md): the report and the poster, and
# the interactive simulator end to end. Skipped (exit 77) where Chromium or playwright-core is
# missing; not in instrumented builds (presentation only, and far slower there).
find_program(MMGKIT_NODE node)
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  if(MMGKIT_NODE)
    set(browser_dir ${CMAKE_CURRENT_SOURCE_DIR}/browser)
    add_test(NAME Browser.ReportAndPosterLoadWithEveryFigure
      COMMAND ${MMGKIT_NODE} ${browser_dir}/pages.mjs $<TARGET_FILE:mmgkit>
              ${PROJECT_BINARY_DIR}/screenshots)
    add_test(NAME Browser.ServeOrdersSavedAndReplayedBitForBit
      COMMAND ${MMGKIT_NODE} ${browser_dir}/serve_e2e.mjs $<TARGET_FILE:mmgkit>
              ${PROJECT_BINARY_DIR}/screenshots)
    set_tests_properties(Browser.ReportAndPosterLoadWithEveryFigure
      Browser.ServeOrdersSavedAndReplayedBitForBit PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
      RUN_SERIAL TRUE)
  else()
    message(STATUS "browser tests: node not found, not registered (install nodejs and npm)")
  endif()
endif()

if(NOT MMGKIT_BUILD_BENCHMARKS)
  return()
endif()
find_package(benchmark REQUIRED)
add_executable(mmgkit_bench bench/model_bench.cc bench/estimate_bench.cc bench/identify_bench.cc
  bench/batch_bench.cc)
target_include_directories(mmgkit_bench PRIVATE ${PROJECT_SOURCE_DIR})  # "apps/batch.h"
target_compile_definitions(mmgkit_bench PRIVATE MMGKIT_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  MMGKIT_SHARED_DIR="${MMGKIT_SHARED_DIR}")
target_link_libraries(mmgkit_bench PRIVATE mmgkit_cli mmgkit::identify mmgkit::estimators mmgkit::database
  mmgkit::simulate
  benchmark::benchmark
  mmgkit_warnings)


