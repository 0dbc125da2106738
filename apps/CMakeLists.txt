if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/snarc/CMakeLists.txt)
  add_subdirectory(snarc)
endif()
