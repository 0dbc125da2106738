# Tests of the MuJoCo plant backend; only when the backend is built.
if(NOT TARGET snarc::mujoco)
  return()
endif()
# Imported targets are directory-scoped: find MuJoCo again for the test's direct use.
find_package(mujoco REQUIRED)
snarc_add_test(test_mujoco_plant
  SOURCES test_mujoco_plant.cpp
  LIBS snarc::mujoco snarc::plant mujoco::mujoco)
target_compile_definitions(test_mujoco_plant PRIVATE
  SNARC_MUJOCO_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
