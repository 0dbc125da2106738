# Tests of the fast variant (include/snarc/core/fast): error bounds of the fixed-point kernels
# and saturations,
# the fixed-point RBF layer against double, the controller against Controller<double>, its
# certificate on random inputs, and no heap use in step().
snarc_add_test(test_core_fast_fixed SOURCES test_fixed.cpp LIBS snarc::core)
snarc_add_test(test_core_fast_saturation SOURCES test_fixed_saturation.cpp LIBS snarc::core)
snarc_add_test(test_core_fast_rbf SOURCES test_fixed_rbf.cpp LIBS snarc::core)
snarc_add_test(test_core_fast_controller SOURCES test_fast_controller.cpp LIBS snarc::core)
snarc_add_test(test_core_fast_allocation SOURCES test_fast_allocation.cpp LIBS snarc::core)
target_include_directories(test_core_fast_rbf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_include_directories(test_core_fast_controller PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_include_directories(test_core_fast_allocation PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
