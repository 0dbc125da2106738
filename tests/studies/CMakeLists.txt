# The studies engine: aggregates against exact computation, the runner's ordering, checkpoints
# and resume, grids; Monte Carlo identical for any thread count.
if(NOT TARGET snarc::studies)
  return()
endif()
snarc_add_test(test_studies SOURCES test_aggregate.cpp test_runner.cpp test_grid.cpp test_montecarlo_study.cpp
               test_paired.cpp
               LIBS snarc::studies)
target_include_directories(test_studies PRIVATE ${PROJECT_SOURCE_DIR}/tests/sim)
