# snarc firmware: a separate CMake project for the Cortex-M3, configured with the toolchain
# file of the main tree:
#   cmake -S firmware -B build/fw -DCMAKE_TOOLCHAIN_FILE=../cmake/arm-none-eabi.cmake
#   cmake --build build/fw -j2
# Images: snarc_fw_bench / snarc_fw_loop (QEMU mps2-an385), snarc_fw_due_* (Arduino Due,
# compile-only here). Targets fw_core_headers (each core header compiled alone) and fw_size.
cmake_minimum_required(VERSION 3.25)
project(snarc_firmware VERSION 0.1.0 LANGUAGES C CXX ASM)

if(NOT CMAKE_CROSSCOMPILING)
  message(FATAL_ERROR "Configure the firmware with -DCMAKE_TOOLCHAIN_FILE=<repo>/cmake/arm-none-eabi.cmake")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Optimisation: -O2 by default (instruction counts in docs/embedded.md are at -O2).
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_C_FLAGS_RELEASE "-O2 -DNDEBUG")
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")

set(SNARC_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)
set(SNARC_FW_SCALAR float CACHE STRING "Controller scalar type in the firmware")
set(SNARC_FW_ELL_LIST 16 32 64 CACHE STRING "RBF sizes for the footprint / timing images")

# Strict warnings for every firmware target.
add_library(fw_options INTERFACE)
target_compile_options(fw_options INTERFACE
  -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion
  $<$<COMPILE_LANGUAGE:CXX>:-Wold-style-cast -Wnon-virtual-dtor>)
target_include_directories(fw_options INTERFACE ${SNARC_ROOT}/include platform src)
target_compile_definitions(fw_options INTERFACE SNARC_FW_SCALAR=${SNARC_FW_SCALAR})

include(cmake/FirmwareTargets.cmake)

# Target support: startup and C++ runtime stubs (all targets), then one platform each.
set(FW_COMMON platform/startup.cpp platform/cxx_runtime.cpp src/line.cpp)
set(FW_QEMU ${FW_COMMON} platform/vectors_mps2_an385.cpp platform/platform_qemu.cpp)
set(FW_DUE ${FW_COMMON} platform/vectors_sam3x8e.cpp platform/platform_due.cpp
    platform/sam3x8e_clock.cpp)

# Benchmark image: counter calibration, soft-float library, controller step per ell.
snarc_fw_image(snarc_fw_bench LDSCRIPT platform/mps2_an385.ld
  SOURCES ${FW_QEMU} src/main_bench.cpp src/instr_count.cpp src/calibration.cpp
          src/libm_bench.cpp src/reference.cpp)

# Host plant model compiled into the QEMU image (same equations and defaults as the host).
set(FW_PLANT ${SNARC_ROOT}/src/plant/arm2.cpp ${SNARC_ROOT}/src/plant/friction.cpp
    ${SNARC_ROOT}/src/plant/dc_motor.cpp ${SNARC_ROOT}/src/plant/disturbance.cpp
    ${SNARC_ROOT}/src/plant/analytic_plant2.cpp)
set(FW_LOOP src/main_loop.cpp src/instr_count.cpp src/reference.cpp)

# Processor-in-the-loop image: controller in the SysTick interrupt against the in-image plant.
snarc_fw_image(snarc_fw_loop LDSCRIPT platform/mps2_an385.ld
  SOURCES ${FW_QEMU} ${FW_LOOP} ${FW_PLANT} src/sim_world.cpp src/board_qemu_sim.cpp
  DEFINES SNARC_FW_QEMU=1 SNARC_FW_ELL=32)

# Arduino Due images, one per network size: compile-only here, and the footprint per ell.
foreach(ell ${SNARC_FW_ELL_LIST})
  snarc_fw_image(snarc_fw_due_l${ell} LDSCRIPT platform/sam3x8e.ld
    SOURCES ${FW_DUE} ${FW_LOOP} src/board_due.cpp
    DEFINES SNARC_FW_QEMU=0 SNARC_FW_ELL=${ell})
endforeach()

# Compile-only proof that every core header builds for the M3 with Scalar = float, N = 2.
include(cmake/CoreHeaders.cmake)

# Size report of every image.
string(REPLACE ";" "|" fw_images_arg "${SNARC_FW_IMAGES}")
add_custom_target(fw_size
  COMMAND ${CMAKE_SIZE} -B -d ${SNARC_FW_IMAGES}
  COMMAND ${CMAKE_COMMAND} -DSIZE=${CMAKE_SIZE} -DIMAGES=${fw_images_arg}
          -P ${SNARC_ROOT}/scripts/firmware/size_report.cmake
  DEPENDS ${SNARC_FW_IMAGE_TARGETS}
  COMMENT "arm-none-eabi-size of the firmware images"
  VERBATIM)
