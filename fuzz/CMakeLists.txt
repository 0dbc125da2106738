# libFuzzer targets (clang only): configure with -DCMAKE_CXX_COMPILER=clang++ -DSNARC_BUILD_FUZZERS=ON.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SNARC_BUILD_FUZZERS needs clang (set CMAKE_CXX_COMPILER=clang++)")
endif()
set(SNARC_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)

add_executable(fuzz_step fuzz_step.cpp)
target_link_libraries(fuzz_step PRIVATE snarc::core)
target_compile_options(fuzz_step PRIVATE ${SNARC_FUZZ_FLAGS})
target_link_options(fuzz_step PRIVATE ${SNARC_FUZZ_FLAGS})

add_executable(fuzz_fast_step fuzz_fast_step.cpp)
target_link_libraries(fuzz_fast_step PRIVATE snarc::core)
target_compile_options(fuzz_fast_step PRIVATE ${SNARC_FUZZ_FLAGS})
target_link_options(fuzz_fast_step PRIVATE ${SNARC_FUZZ_FLAGS})

if(TARGET snarc::io)
  add_executable(fuzz_scenario fuzz_scenario.cpp)
  target_link_libraries(fuzz_scenario PRIVATE snarc::io)
  target_compile_options(fuzz_scenario PRIVATE ${SNARC_FUZZ_FLAGS})
  target_link_options(fuzz_scenario PRIVATE ${SNARC_FUZZ_FLAGS})
endif()
