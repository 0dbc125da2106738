# Processor-in-the-loop test of the firmware: builds the Cortex-M3 images with the
# arm-none-eabi toolchain (a separate CMake project, ../../firmware), runs them under
# qemu-system-arm (mps2-an385, semihosting, -icount) and checks their output, and runs
# the same control loop on the host to compare the indices. Skipped (with a message) only
# when arm-none-eabi-g++ or qemu-system-arm is missing.
find_program(SNARC_ARM_GXX arm-none-eabi-g++)
find_program(SNARC_QEMU_ARM qemu-system-arm)
set(SNARC_FIRMWARE_IMAGE_DIR "" CACHE PATH
    "Directory with prebuilt snarc_fw_bench.elf and snarc_fw_loop.elf (empty: build them here)")

set(fw_src ${PROJECT_SOURCE_DIR}/firmware)
set(fw_skip "")
set(fw_image_dir "${SNARC_FIRMWARE_IMAGE_DIR}")
if(NOT SNARC_QEMU_ARM)
  set(fw_skip "qemu-system-arm is not installed")
elseif(NOT fw_image_dir AND NOT SNARC_ARM_GXX)
  set(fw_skip "arm-none-eabi-g++ is not installed")
endif()

# Build the firmware as an external project with the toolchain file (host flags stay out).
if(NOT fw_skip AND NOT fw_image_dir)
  include(ExternalProject)
  set(fw_image_dir ${CMAKE_BINARY_DIR}/firmware)
  ExternalProject_Add(snarc_firmware_images
    SOURCE_DIR ${fw_src}
    BINARY_DIR ${fw_image_dir}
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/arm-none-eabi.cmake
               -DCMAKE_BUILD_TYPE=Release
    INSTALL_COMMAND ""
    BUILD_ALWAYS ON
    BUILD_BYPRODUCTS ${fw_image_dir}/snarc_fw_bench.elf ${fw_image_dir}/snarc_fw_loop.elf)
endif()

# The host side: the firmware's control loop compiled for the host against the same
# simulated world, so the QEMU run can be compared with it.
set(plant_src arm2.cpp friction.cpp dc_motor.cpp disturbance.cpp analytic_plant2.cpp)
list(TRANSFORM plant_src PREPEND ${PROJECT_SOURCE_DIR}/src/plant/)
snarc_add_test(firmware_pil_test
  SOURCES firmware_pil_test.cpp host_board.cpp qemu_run.cpp
          ${fw_src}/src/reference.cpp ${fw_src}/src/sim_world.cpp
          $<$<NOT:$<TARGET_EXISTS:snarc::plant>>:${plant_src}>
  LIBS snarc::core $<TARGET_NAME_IF_EXISTS:snarc::plant>)
target_include_directories(firmware_pil_test PRIVATE ${fw_src}/src ${fw_src}/platform)
target_compile_definitions(firmware_pil_test PRIVATE
  SNARC_FW_SCALAR=float SNARC_FW_QEMU=0
  SNARC_FW_IMAGE_DIR="${fw_image_dir}"
  SNARC_QEMU_ARM="${SNARC_QEMU_ARM}"
  SNARC_FW_SKIP_REASON="${fw_skip}")
if(TARGET snarc_firmware_images)
  add_dependencies(firmware_pil_test snarc_firmware_images)
endif()
