# The snarc command-line tool: run / compare / montecarlo / show scenarios.
find_package(CLI11 REQUIRED)

# Embed scenarios/paper_scara.yaml (re-configured when it changes).
set(_paper_yaml ${PROJECT_SOURCE_DIR}/scenarios/paper_scara.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_paper_yaml})
file(READ ${_paper_yaml} SNARC_PAPER_SCARA_YAML)
configure_file(builtin_scenarios.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_scenarios.cpp @ONLY)

add_executable(snarc
  main.cpp
  scenario_source.cpp
  cmd_show.cpp
  cmd_run.cpp
  cmd_montecarlo.cpp
  cmd_tune.cpp
  tune_options.cpp
  cmd_inspect.cpp
  model_source.cpp
  cmd_sweep.cpp
  sweep_study.cpp
  study_cli.cpp
  output_dir.cpp
  guard.cpp
  preflight.cpp
  cmd_recover.cpp
  bundled.cpp
  series_output.cpp
  series_text.cpp  # one series value as text
  cmd_pil.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_scenarios.cpp)
target_include_directories(snarc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Bundled scenario files (builtin:<name>): the source tree's, for runs from the build tree.
target_compile_definitions(snarc PRIVATE SNARC_SOURCE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
target_link_libraries(snarc PRIVATE snarc::io snarc::sim snarc::report snarc::studies CLI11::CLI11)
target_link_libraries(snarc PRIVATE snarc::tune)  # snarc tune
find_package(ZLIB REQUIRED)  # series_*.csv.gz (series_output.cpp)
target_link_libraries(snarc PRIVATE ZLIB::ZLIB)
target_link_libraries(snarc PRIVATE snarc::pil)  # snarc pil
set_target_properties(snarc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(TARGET snarc::model)
  target_link_libraries(snarc PRIVATE snarc::model)
  target_compile_definitions(snarc PRIVATE SNARC_APP_HAS_MODEL=1)
endif()
snarc_set_warnings(snarc)
