# Benchmarks of issue 7 (Google Benchmark) and the simulator's allocation check.
find_package(benchmark REQUIRED)

# Non-inlined wrappers and shared scenario: their own library, so the loops cannot see through them.
add_library(snarc_bench_support STATIC support.cpp)
target_include_directories(snarc_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(snarc_bench_support PUBLIC snarc::core snarc::plant snarc::sim)
target_compile_definitions(snarc_bench_support PUBLIC SNARC_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
snarc_set_warnings(snarc_bench_support)
# Optional backends: MuJoCo plants and the YAML scenario loader.
if(TARGET snarc::mujoco)
  target_link_libraries(snarc_bench_support PUBLIC snarc::mujoco)
  target_compile_definitions(snarc_bench_support PUBLIC SNARC_BENCH_HAS_MUJOCO=1)
endif()
if(TARGET snarc::io)
  target_link_libraries(snarc_bench_support PUBLIC snarc::io)
  target_compile_definitions(snarc_bench_support PUBLIC SNARC_BENCH_HAS_IO=1)
endif()

# The benchmark binary.
add_executable(snarc_bench bench_main.cpp)
target_link_libraries(snarc_bench PRIVATE snarc_bench_support benchmark::benchmark)
snarc_set_warnings(snarc_bench)

# Allocation check: no heap use per sample in simulate() (a test, not a benchmark).
add_executable(snarc_alloc_check alloc_check.cpp)
target_link_libraries(snarc_alloc_check PRIVATE snarc_bench_support)
snarc_set_warnings(snarc_alloc_check)
if(SNARC_BUILD_TESTS)
  add_test(NAME snarc_alloc_check COMMAND snarc_alloc_check)
endif()
