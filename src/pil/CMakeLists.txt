# Processor-in-the-loop, host side (snarc::pil): the serial line and the run (`snarc pil`).
add_library(snarc_pil STATIC pil_host.cpp serial_link.cpp serial_baud.cpp)
add_library(snarc::pil ALIAS snarc_pil)
target_include_directories(snarc_pil PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
# make_plant.hpp: the simulator's plant factory (internal to snarc::sim), so the PIL runs the same plant.
target_include_directories(snarc_pil PRIVATE ${PROJECT_SOURCE_DIR}/src/sim)
target_link_libraries(snarc_pil PUBLIC snarc::sim)
snarc_set_warnings(snarc_pil)
# make_plant.hpp must see the same configuration as in snarc::sim (one definition of make_plant).
if(TARGET snarc::mujoco)
  target_compile_definitions(snarc_pil PRIVATE SNARC_HAS_MUJOCO=1)
endif()
