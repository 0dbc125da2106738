# Plant models, actuators/sensors and the desired trajectories.
snarc_add_test(test_plant_arm2 SOURCES test_arm2.cpp LIBS snarc::plant)
snarc_add_test(test_plant_actuators SOURCES test_actuators.cpp LIBS snarc::plant)
snarc_add_test(test_plant_analytic SOURCES test_analytic_plant2.cpp LIBS snarc::plant)
snarc_add_test(test_plant_analytic_dopri5 SOURCES test_analytic_plant2_dopri5.cpp LIBS snarc::plant)
snarc_add_test(test_plant_voltage_budget SOURCES test_voltage_budget.cpp LIBS snarc::plant)
snarc_add_test(test_plant_trajectory SOURCES ../sim/test_trajectory.cpp LIBS snarc::plant)
