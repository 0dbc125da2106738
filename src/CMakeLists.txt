# Host-side libraries: plant models, simulator, scenario I/O, reports.
foreach(area plant sim io report mujoco)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
