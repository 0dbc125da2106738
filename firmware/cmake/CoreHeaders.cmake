# fw_core_headers: one translation unit per include/snarc/core/*.hpp, compiled for the M3
# with Scalar = float and N = 2 (proof that the core builds unchanged for the MCU).
file(GLOB SNARC_CORE_HEADERS CONFIGURE_DEPENDS ${SNARC_ROOT}/include/snarc/core/*.hpp)
set(core_tus "")
foreach(header ${SNARC_CORE_HEADERS})
  get_filename_component(stem ${header} NAME_WE)
  set(SNARC_CORE_HEADER "snarc/core/${stem}.hpp")
  set(tu ${CMAKE_CURRENT_BINARY_DIR}/core_headers/${stem}.cpp)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/check/core_header.cpp.in ${tu} @ONLY)
  list(APPEND core_tus ${tu})
endforeach()
add_library(fw_core_headers OBJECT ${core_tus} check/core_instantiate.cpp)
target_link_libraries(fw_core_headers PRIVATE fw_options)
