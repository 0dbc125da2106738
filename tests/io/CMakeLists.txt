# Scenario loader: round trip, defaults, inheritance, overrides, error locations.
snarc_add_test(test_io_loader SOURCES test_loader.cpp test_overrides.cpp test_tune_section.cpp LIBS snarc::io snarc::sim yaml-cpp)
target_compile_definitions(test_io_loader PRIVATE SNARC_IO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET snarc::mujoco)
  target_compile_definitions(test_io_loader PRIVATE SNARC_IO_HAVE_MUJOCO=1)
endif()
snarc_add_test(test_io_paper_scenario SOURCES test_paper_scenario.cpp LIBS snarc::io)
snarc_add_test(test_io_trajectory SOURCES test_trajectory_io.cpp LIBS snarc::io snarc::sim)
target_compile_definitions(test_io_trajectory PRIVATE SNARC_IO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
