# fw_core_headers: one translation unit per include/snarc/core/*.hpp and core/fast/*.hpp,
# compiled for the M3 with Scalar = float and N = 2 (proof that the core builds unchanged for
# the MCU, each header on its own).
file(GLOB_RECURSE SNARC_CORE_HEADERS CONFIGURE_DEPENDS RELATIVE ${SNARC_ROOT}/include/snarc/core
     ${SNARC_ROOT}/include/snarc/core/*.hpp)
set(core_tus "")
foreach(rel ${SNARC_CORE_HEADERS})
  string(REPLACE "/" "_" stem ${rel})
  string(REGEX REPLACE "\\.hpp$" "" stem ${stem})
  set(SNARC_CORE_HEADER "snarc/core/${rel}")
  set(tu ${CMAKE_CURRENT_BINARY_DIR}/core_headers/${stem}.cpp)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/check/core_header.cpp.in ${tu} @ONLY)
  list(APPEND core_tus ${tu})
endforeach()
add_library(fw_core_headers OBJECT ${core_tus} check/core_instantiate.cpp)
target_link_libraries(fw_core_headers PRIVATE fw_options)
