snarc_add_test(test_core_saturation SOURCES test_saturation.cpp LIBS snarc::core)
snarc_add_test(test_core_rbf SOURCES test_rbf.cpp LIBS snarc::core)
snarc_add_test(test_core_projection SOURCES test_projection.cpp LIBS snarc::core)
snarc_add_test(test_core_observer SOURCES test_observer.cpp LIBS snarc::core)
snarc_add_test(test_core_controller SOURCES test_controller.cpp LIBS snarc::core)
snarc_add_test(test_core_certificate SOURCES test_certificate.cpp LIBS snarc::core)
snarc_add_test(test_core_allocation SOURCES test_allocation.cpp LIBS snarc::core)
snarc_add_test(test_core_bad_input SOURCES test_bad_input.cpp LIBS snarc::core)
snarc_add_test(test_core_vector_step SOURCES test_vector_step.cpp LIBS snarc::core)

# The same tests built for x86-64-v3 (AVX2 + FMA: exp_neg's polynomial fused, vector_math.hpp),
# run only on a CPU that has both (exit 77 = skipped). Not needed in a -march build already.
if(NOT SNARC_HOST_ARCH AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_executable(test_core_vector_step_v3 test_vector_step.cpp)
  target_link_libraries(test_core_vector_step_v3 PRIVATE snarc::core snarc_test_main)
  snarc_set_warnings(test_core_vector_step_v3)
  target_compile_options(test_core_vector_step_v3 PRIVATE -march=x86-64-v3 -ffp-contract=off)
  add_test(NAME core.vector_step_x86_64_v3
           COMMAND sh -c "grep -qw avx2 /proc/cpuinfo && grep -qw fma /proc/cpuinfo || exit 77; exec \"$0\""
                   $<TARGET_FILE:test_core_vector_step_v3>)
  set_tests_properties(core.vector_step_x86_64_v3 PROPERTIES SKIP_RETURN_CODE 77)
endif()

# The core must compile without exceptions and RTTI, with double promotion warned as an error:
# this target fails the build if it does not. The test then runs the resulting program.
add_executable(test_core_embedded_flags embedded_flags.cpp)
target_link_libraries(test_core_embedded_flags PRIVATE snarc::core)
target_compile_options(test_core_embedded_flags PRIVATE -fno-exceptions -fno-rtti -Wall -Wextra
  -Wconversion -Wshadow -Wdouble-promotion -Werror)
add_test(NAME core.embedded_flags COMMAND test_core_embedded_flags)
add_subdirectory(fast)

# find_package(snarc) + snarc::core from an installed tree, as a user's project does it.
add_test(NAME core.find_package
         COMMAND ${CMAKE_COMMAND} -DBIN=${PROJECT_BINARY_DIR} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/find_package_check -P ${CMAKE_CURRENT_SOURCE_DIR}/install_check.cmake)
