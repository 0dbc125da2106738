# Host-side libraries: plant models, simulator, scenario I/O, reports.
set(SNARC_SRC_AREAS "plant;mujoco;sim;report;io;studies;tune" CACHE STRING "Library folders to build (in dependency order)")
# Model import (MJCF/URDF rewrite, limits, inspect) sits below the MuJoCo plant, which uses it.
add_subdirectory(model)
foreach(area IN LISTS SNARC_SRC_AREAS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
# Processor-in-the-loop host side (snarc pil).
add_subdirectory(pil)
