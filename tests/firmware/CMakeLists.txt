# Processor-in-the-loop test of the firmware: builds the Cortex-M3 images with the
# arm-none-eabi toolchain (a separate CMake project, ../../firmware), runs them under
# qemu-system-arm (mps2-an385, semihosting, -icount) and checks their output, and runs
# the same control loop on the host to compare the indices. Skipped (with a message) only
# when arm-none-eabi-g++ or qemu-system-arm is missing.
find_program(SNARC_ARM_GXX arm-none-eabi-g++)
find_program(SNARC_QEMU_ARM qemu-system-arm)
set(SNARC_FIRMWARE_IMAGE_DIR "" CACHE PATH
    "Directory with prebuilt snarc_fw_bench.elf, snarc_fw_loop.elf and snarc_fw_loop_fast.elf (empty: build them here)")

set(fw_src ${PROJECT_SOURCE_DIR}/firmware)
# Plant RK4 step inside the QEMU loop images and the host-side loop, s: 0.5 ms (the scenario: 0.1 ms;
# 0.1 ms makes the QEMU runs 5x slower and the plant longer than the SysTick period).
set(SNARC_FW_PIL_PLANT_STEP 5e-4 CACHE STRING "Plant RK4 step of the firmware loop under QEMU, s")
set(fw_skip "")
set(fw_image_dir "${SNARC_FIRMWARE_IMAGE_DIR}")
if(NOT SNARC_QEMU_ARM)
  set(fw_skip "qemu-system-arm is not installed")
elseif(NOT fw_image_dir AND NOT SNARC_ARM_GXX)
  set(fw_skip "arm-none-eabi-g++ is not installed")
endif()

# The firmware's scenario header, generated from the shipped scenario by a host tool that
# builds the controller's parameters as the simulator does (firmware/tools/gen_fw_params).
# The firmware images and the host-side loop below use this fresh copy; the test checks that
# the checked-in copy (firmware/src/generated/fw_scenario.hpp) is identical.
set(fw_scenario_yaml ${PROJECT_SOURCE_DIR}/scenarios/paper_scara.yaml)
set(fw_scenario_dir ${CMAKE_CURRENT_BINARY_DIR}/fw_scenario)
add_executable(gen_fw_params ${fw_src}/tools/gen_fw_params.cpp ${fw_src}/tools/fw_params_gen.cpp)
target_link_libraries(gen_fw_params PRIVATE snarc::io snarc::sim)
snarc_set_warnings(gen_fw_params)
add_custom_command(
  OUTPUT ${fw_scenario_dir}/fw_scenario.hpp
  COMMAND ${CMAKE_COMMAND} -E make_directory ${fw_scenario_dir}
  COMMAND gen_fw_params ${fw_scenario_yaml} eq29 ${fw_scenario_dir}/fw_scenario.hpp scenarios/paper_scara.yaml
  DEPENDS gen_fw_params ${fw_scenario_yaml}
  COMMENT "Generating the firmware's scenario header from scenarios/paper_scara.yaml"
  VERBATIM)
add_custom_target(fw_scenario_header DEPENDS ${fw_scenario_dir}/fw_scenario.hpp)

# Build the firmware as an external project with the toolchain file (host flags stay out).
if(NOT fw_skip AND NOT fw_image_dir)
  include(ExternalProject)
  set(fw_image_dir ${CMAKE_BINARY_DIR}/firmware)
  ExternalProject_Add(snarc_firmware_images
    DEPENDS fw_scenario_header
    SOURCE_DIR ${fw_src}
    BINARY_DIR ${fw_image_dir}
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/arm-none-eabi.cmake
               -DCMAKE_BUILD_TYPE=Release
               -DSNARC_FW_SCENARIO_DIR=${fw_scenario_dir}
               -DSNARC_FW_PLANT_STEP=${SNARC_FW_PIL_PLANT_STEP}
    INSTALL_COMMAND ""
    BUILD_ALWAYS ON
    BUILD_BYPRODUCTS ${fw_image_dir}/snarc_fw_bench.elf ${fw_image_dir}/snarc_fw_loop.elf
                     ${fw_image_dir}/snarc_fw_loop_fast.elf ${fw_image_dir}/snarc_fw_loop_overrun.elf
                     ${fw_image_dir}/snarc_fw_loop_hang.elf ${fw_image_dir}/snarc_fw_pil.elf)
endif()

# The host side: the firmware's control loop compiled for the host against the same
# simulated world, so the QEMU run can be compared with it.
set(plant_src arm2.cpp friction.cpp dc_motor.cpp disturbance.cpp analytic_plant2.cpp)
list(TRANSFORM plant_src PREPEND ${PROJECT_SOURCE_DIR}/src/plant/)
snarc_add_test(firmware_pil_test
  SOURCES firmware_pil_test.cpp host_board.cpp qemu_run.cpp
          ${fw_src}/src/reference.cpp ${fw_src}/src/sim_world.cpp ${fw_src}/tools/fw_params_gen.cpp
          ${fw_src}/src/trace_marks.cpp
          $<$<NOT:$<TARGET_EXISTS:snarc::plant>>:${plant_src}>
  LIBS snarc::core snarc::io snarc::sim $<TARGET_NAME_IF_EXISTS:snarc::plant>)
add_dependencies(firmware_pil_test fw_scenario_header)
target_include_directories(firmware_pil_test PRIVATE ${fw_scenario_dir} ${fw_src}/src ${fw_src}/platform ${fw_src}/tools)
target_compile_definitions(firmware_pil_test PRIVATE
  SNARC_FW_SCALAR=float SNARC_FW_QEMU=0 SNARC_FW_PLANT_STEP=${SNARC_FW_PIL_PLANT_STEP}
  SNARC_SCENARIO_YAML="${fw_scenario_yaml}"
  SNARC_FW_CHECKED_IN_HEADER="${fw_src}/src/generated/fw_scenario.hpp"
  SNARC_FW_IMAGE_DIR="${fw_image_dir}"
  SNARC_QEMU_ARM="${SNARC_QEMU_ARM}"
  SNARC_FW_SKIP_REASON="${fw_skip}")
if(TARGET snarc_firmware_images)
  add_dependencies(firmware_pil_test snarc_firmware_images)
endif()

# The firmware's tabulated reference against the double reference (host only).
snarc_add_test(firmware_reference_table_test
  SOURCES reference_table_test.cpp ${fw_src}/src/reference.cpp
  LIBS snarc::core snarc::sim)
add_dependencies(firmware_reference_table_test fw_scenario_header)
target_include_directories(firmware_reference_table_test PRIVATE ${fw_scenario_dir} ${fw_src}/src)
target_compile_definitions(firmware_reference_table_test PRIVATE SNARC_FW_SCALAR=float)

# Cycle model of the Due's Cortex-M3 + flash (firmware/tools/cycles): its unit tests against
# hand-timed sequences, and the estimate of each loop image's step and handler from a QEMU
# execution profile (a TCG plugin built here for the host).
find_program(SNARC_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(SNARC_SYSTEM_PYTHON3)
  add_test(NAME firmware_cycle_model
           COMMAND ${SNARC_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/cycle_model_test.py)
endif()
add_library(cycle_trace MODULE ${fw_src}/tools/cycles/cycle_trace_plugin.cpp)
set_target_properties(cycle_trace PROPERTIES CXX_VISIBILITY_PRESET hidden)
# QEMU (not instrumented) loads it: no sanitizer instrumentation even in the ASan build.
target_compile_options(cycle_trace PRIVATE -fno-sanitize=all)
# The link too: CMAKE_CXX_FLAGS (-fsanitize=...) reach the link line and would pull in the ASan runtime.
target_link_options(cycle_trace PRIVATE -fno-sanitize=all)
snarc_set_warnings(cycle_trace)
find_program(SNARC_ARM_NM arm-none-eabi-nm)
if(SNARC_SYSTEM_PYTHON3 AND SNARC_ARM_NM AND NOT fw_skip)
  add_test(NAME firmware_cycles
           COMMAND ${SNARC_SYSTEM_PYTHON3} ${fw_src}/tools/cycles/run_cycles.py
                   --qemu ${SNARC_QEMU_ARM} --nm ${SNARC_ARM_NM} --plugin $<TARGET_FILE:cycle_trace>
                   ${fw_image_dir}/snarc_fw_loop_fast.elf ${fw_image_dir}/snarc_fw_loop.elf)
  set_tests_properties(firmware_cycles PROPERTIES TIMEOUT 600)
  add_dependencies(firmware_pil_test cycle_trace)
endif()

# The sample handler's integer unit conversions against the double formulas (host only).
snarc_add_test(firmware_loop_convert_test SOURCES loop_convert_test.cpp)
target_include_directories(firmware_loop_convert_test PRIVATE ${fw_src}/src ${PROJECT_SOURCE_DIR}/include)

# The Due's timer, UART, watchdog and vector-table settings (host only).
snarc_add_test(firmware_due_config_test SOURCES due_config_test.cpp)
target_include_directories(firmware_due_config_test PRIVATE ${fw_src}/platform)

# The PIL wire protocol shared by firmware and host (include/snarc/pil/protocol.hpp).
snarc_add_test(firmware_pil_protocol_test SOURCES pil_protocol_test.cpp)
target_include_directories(firmware_pil_protocol_test PRIVATE ${PROJECT_SOURCE_DIR}/include)

# Processor in the loop over QEMU's serial chardev (a Unix socket): `snarc pil` against
# snarc_fw_pil.elf, with injected frame faults, a board that stops and one that stays silent.
if(SNARC_SYSTEM_PYTHON3 AND NOT fw_skip AND TARGET snarc)
  add_test(NAME firmware_pil_serial
           COMMAND ${SNARC_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/pil_serial_test.py
                   --qemu ${SNARC_QEMU_ARM} --snarc $<TARGET_FILE:snarc>
                   --image ${fw_image_dir}/snarc_fw_pil.elf --scenario ${fw_scenario_yaml})
  set_tests_properties(firmware_pil_serial PROPERTIES TIMEOUT 300)
endif()

# The MCU side of the PIL protocol (firmware/src/pil_session.hpp), host only.
snarc_add_test(firmware_pil_session_test SOURCES pil_session_test.cpp LIBS snarc::core)
target_include_directories(firmware_pil_session_test PRIVATE ${fw_src}/src ${PROJECT_SOURCE_DIR}/include)
