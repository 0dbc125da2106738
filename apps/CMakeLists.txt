# The snarc command-line tool needs the scenario loader (snarc::io) and the reports.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/snarc/CMakeLists.txt AND TARGET snarc::io AND TARGET snarc::report)
  add_subdirectory(snarc)
endif()
