snarc_add_test(test_sim_indices SOURCES test_indices.cpp LIBS snarc::sim)
snarc_add_test(test_sim_closed_loop SOURCES test_closed_loop.cpp LIBS snarc::sim)
snarc_add_test(test_sim_montecarlo SOURCES test_montecarlo.cpp LIBS snarc::sim)
