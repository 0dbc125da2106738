# The snarc command-line tool needs the scenario loader (snarc::io).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/snarc/CMakeLists.txt AND TARGET snarc::io)
  add_subdirectory(snarc)
endif()
