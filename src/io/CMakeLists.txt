# Scenario files (snarc::io): YAML loader with full validation, dump, --set overrides.
find_package(yaml-cpp REQUIRED)

add_library(snarc_io STATIC
  error.cpp
  yaml_reader.cpp
  schema_timing.cpp
  schema_plant.cpp
  schema_model_limits.cpp
  schema_trajectory.cpp
  schema_initial.cpp
  schema_snarc.cpp
  schema_controller.cpp
  load.cpp
  overrides.cpp
  dump.cpp
  study.cpp)
add_library(snarc::io ALIAS snarc_io)
target_include_directories(snarc_io PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_compile_features(snarc_io PUBLIC cxx_std_20)
# The loader calls sim::check_scenario; plant params validate() live in snarc::plant.
target_link_libraries(snarc_io PUBLIC snarc::sim snarc::plant snarc::core yaml-cpp)
if(TARGET snarc::model)
  target_link_libraries(snarc_io PRIVATE snarc::model)
  target_compile_definitions(snarc_io PRIVATE SNARC_IO_HAS_MODEL=1)
endif()
snarc_set_warnings(snarc_io)
