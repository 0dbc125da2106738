cmake_minimum_required(VERSION 3.25)
project(snarc VERSION 0.1.0 LANGUAGES CXX C
        DESCRIPTION "Saturated neural adaptive robust output-feedback control of robot manipulators")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SNARC_BUILD_TESTS "Build the unit tests" ON)
option(SNARC_BUILD_APPS "Build the simulator, scenario loader and the snarc CLI" ON)
option(SNARC_BUILD_BENCH "Build the benchmarks (Google Benchmark)" OFF)
option(SNARC_WITH_MUJOCO "Build the MuJoCo plant backend when MuJoCo is found" ON)
option(SNARC_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(SNARC_BUILD_PYTHON "Build the Python module snarc (when pybind11 and Python3 are found)" ON)

# Instruction set of the host build (the firmware is a project of its own, never affected).
# Empty = the compiler's baseline (x86-64: SSE2), so that binaries run on any x86-64 machine.
# x86-64-v3 adds AVX2/FMA for the vectorised controller step (--vector-step) and the plant
# loops. -ffp-contract=off: GCC 12 would otherwise fuse a*b+c into one FMA (one rounding
# instead of two) and the indices would differ from the baseline build's in their last digits;
# without it the wider vectors give the speed and the results stay those of the baseline
# (scripts/bench-arch.sh checks that every output file is identical).
set(SNARC_HOST_ARCH "" CACHE STRING "Host -march: empty (baseline), x86-64-v2, x86-64-v3, x86-64-v4 or native")
set_property(CACHE SNARC_HOST_ARCH PROPERTY STRINGS "" x86-64-v2 x86-64-v3 x86-64-v4 native)
if(SNARC_HOST_ARCH)
  if(NOT SNARC_HOST_ARCH MATCHES "^(x86-64-v2|x86-64-v3|x86-64-v4|native)$")
    message(FATAL_ERROR "SNARC_HOST_ARCH='${SNARC_HOST_ARCH}': allowed are empty, x86-64-v2, x86-64-v3, x86-64-v4, native")
  endif()
  add_compile_options(-march=${SNARC_HOST_ARCH} -ffp-contract=off)
endif()

include(cmake/SnarcWarnings.cmake)
include(GNUInstallDirs)

# The embeddable core: header-only, no heap, no exceptions, no I/O.
add_library(snarc_core INTERFACE)
add_library(snarc::core ALIAS snarc_core)
set_target_properties(snarc_core PROPERTIES EXPORT_NAME core)
target_include_directories(snarc_core INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(snarc_core INTERFACE cxx_std_20)

if(SNARC_BUILD_APPS)
  add_subdirectory(src)
  add_subdirectory(apps)
endif()

add_executable(snarc_quickstart examples/quickstart.cpp)
target_link_libraries(snarc_quickstart PRIVATE snarc::core)
snarc_set_warnings(snarc_quickstart)

if(SNARC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# After the tests: its pytest suite registers with CTest.
if(SNARC_BUILD_APPS AND SNARC_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(SNARC_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(SNARC_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# The rest of the toolkit: libraries, CLI, models, scenarios, examples, docs (cmake/SnarcInstall.cmake).
include(cmake/SnarcInstall.cmake)

# Install and export the core so that find_package(snarc) + snarc::core works.
install(DIRECTORY include/snarc/core DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/snarc)
install(TARGETS snarc_core EXPORT snarcTargets)
install(EXPORT snarcTargets NAMESPACE snarc:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/snarc)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/snarcConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/snarcConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/snarc)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/snarcConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/snarcConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/snarcConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/snarc)
