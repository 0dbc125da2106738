# CMake toolchain file for bare-metal Cortex-M3 (Arduino Due's SAM3X8E, QEMU's mps2-an385)
# with the Arm GNU toolchain and newlib-nano. Use it for the firmware project only:
#   cmake -S firmware -B build/fw -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi.cmake
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

# Compilers and binutils: found on PATH, or under ARM_NONE_EABI_ROOT/bin when it is given.
set(ARM_NONE_EABI_ROOT "" CACHE PATH "Prefix of the arm-none-eabi toolchain (empty: use PATH)")
if(ARM_NONE_EABI_ROOT)
  set(_arm_prefix "${ARM_NONE_EABI_ROOT}/bin/arm-none-eabi-")
else()
  set(_arm_prefix "arm-none-eabi-")
endif()
set(CMAKE_C_COMPILER "${_arm_prefix}gcc")
set(CMAKE_CXX_COMPILER "${_arm_prefix}g++")
set(CMAKE_ASM_COMPILER "${_arm_prefix}gcc")
set(CMAKE_OBJCOPY "${_arm_prefix}objcopy" CACHE FILEPATH "objcopy")
set(CMAKE_SIZE "${_arm_prefix}size" CACHE FILEPATH "size")

# try_compile cannot link without a linker script and startup code: test with a library.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# Core, ABI and code-size flags shared by every translation unit (no FPU: soft float).
set(_arm_cpu "-mcpu=cortex-m3 -mthumb -mfloat-abi=soft")
set(_arm_common "${_arm_cpu} -ffunction-sections -fdata-sections -Wdouble-promotion")
set(CMAKE_C_FLAGS_INIT "${_arm_common}")
set(CMAKE_CXX_FLAGS_INIT
    "${_arm_common} -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit")
set(CMAKE_ASM_FLAGS_INIT "${_arm_cpu}")

# Link: newlib-nano, no host start files (the firmware brings its own), unused sections dropped.
set(CMAKE_EXE_LINKER_FLAGS_INIT
    "${_arm_cpu} --specs=nano.specs --specs=nosys.specs -nostartfiles -Wl,--gc-sections")

# Look for libraries and headers in the target environment only, programs on the host.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
