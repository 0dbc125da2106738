# The snarc CLI, run as a real process: the bad-scenario corpus, exit codes, output folders,
# Monte Carlo (identical files for any thread count).
if(NOT TARGET snarc)
  return()
endif()
snarc_add_test(test_cli SOURCES test_cli.cpp test_cli_corpus.cpp test_determinism.cpp test_montecarlo_cli.cpp LIBS)
target_sources(test_cli PRIVATE test_study_cli.cpp)  # sweep, kill and resume, exit 3
target_compile_definitions(test_cli PRIVATE
  SNARC_CLI="$<TARGET_FILE:snarc>"
  SNARC_BAD_SCENARIOS="${PROJECT_SOURCE_DIR}/tests/io/bad_scenarios"
  SNARC_CLI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_sources(test_cli PRIVATE test_arm6.cpp)
target_sources(test_cli PRIVATE test_reliability.cpp)  # docs/reliability.md: crash, full disk, signals, inputs  # scenarios/arm6_puma.yaml: 6-DOF PUMA on MuJoCo
if(TARGET snarc::model)
  target_sources(test_cli PRIVATE test_model_cli.cpp)  # inspect, --model, tests/model/data
endif()
add_dependencies(test_cli snarc)
# A new line in cases.txt rebuilds the test, so that its cases are discovered again.
set_property(SOURCE test_cli_corpus.cpp APPEND PROPERTY OBJECT_DEPENDS
  ${PROJECT_SOURCE_DIR}/tests/io/bad_scenarios/cases.txt)
target_sources(test_cli PRIVATE test_tune_cli.cpp)  # snarc tune
# The bundled real-arm scenarios (ur5e6, panda7): listed, run by name, tracking.
if(TARGET snarc::mujoco)
  snarc_add_test(test_bundled SOURCES test_bundled.cpp LIBS snarc::io snarc::sim)
  target_compile_definitions(test_bundled PRIVATE SNARC_CLI="$<TARGET_FILE:snarc>" SNARC_CLI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(test_bundled snarc)
endif()
# MPI: -np 2 / -np 3 give the same bytes as one process (montecarlo and sweep).
find_package(MPI COMPONENTS CXX QUIET)
if(TARGET snarc::studies AND MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  add_test(NAME cli_mpi_identical
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/mpi_identical.sh ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:snarc>)
  # Open MPI keeps allocations until exit: LeakSanitizer (asan preset) would flag them as ours.
  set_tests_properties(cli_mpi_identical PROPERTIES TIMEOUT 300 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endif()
# Series streamed to disk (--series, --series-format, --series-precision): flat memory, csv.gz = csv.
find_package(ZLIB REQUIRED)
snarc_add_test(test_series_cli SOURCES test_series_cli.cpp LIBS ZLIB::ZLIB)
target_compile_definitions(test_series_cli PRIVATE SNARC_CLI="$<TARGET_FILE:snarc>" SNARC_CLI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_series_cli snarc)
target_sources(test_cli PRIVATE test_saturation_study.cpp)  # scenarios/studies/saturation.yaml: --study --quick
