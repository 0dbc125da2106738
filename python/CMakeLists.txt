# The Python package `snarc` (compiled module snarc._snarc + pure-Python files), laid out in
# ${CMAKE_BINARY_DIR}/python so that PYTHONPATH=build/<preset>/python imports it; the pytest
# suite, the examples and the pip-install check run as CTest tests.
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "snarc: Python3 or pybind11 not found, the Python module is not built")
  return()
endif()
# An instrumented module cannot load into an uninstrumented interpreter.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  message(STATUS "snarc: sanitizer build, the Python module is not built")
  return()
endif()
message(STATUS "snarc: Python ${Python3_VERSION} + pybind11 ${pybind11_VERSION}, building snarc._snarc")

# The libraries go into a shared object.
foreach(lib snarc_plant snarc_mujoco snarc_model snarc_sim snarc_studies snarc_io snarc_report snarc_tune)
  if(TARGET ${lib})
    set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
endforeach()

# One translation unit per compiled joint count: the CompiledJointCounts line of the one table
# (src/sim/dispatch.hpp), read as src/sim/CMakeLists.txt reads it.
set(_dispatch ${PROJECT_SOURCE_DIR}/src/sim/dispatch.hpp)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_dispatch})
file(STRINGS ${_dispatch} _counts_line REGEX "^using CompiledJointCounts = ")
string(REGEX REPLACE "^[^<]*<([0-9, ]+)>.*$" "\\1" _counts "${_counts_line}")
string(REGEX MATCHALL "[0-9]+" SNARC_JOINT_COUNTS "${_counts}")
set(_py_n_sources)
foreach(SNARC_N IN LISTS SNARC_JOINT_COUNTS)
  configure_file(src/controller_n.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/controller_n${SNARC_N}.cpp @ONLY)
  list(APPEND _py_n_sources ${CMAKE_CURRENT_BINARY_DIR}/controller_n${SNARC_N}.cpp)
endforeach()

set(SNARC_PY_DIR ${CMAKE_BINARY_DIR}/python/snarc)
pybind11_add_module(snarc_python MODULE NO_EXTRAS
  src/module.cpp
  ${_py_n_sources}
  ${PROJECT_SOURCE_DIR}/apps/snarc/scenario_source.cpp
  ${PROJECT_SOURCE_DIR}/apps/snarc/bundled.cpp
  ${PROJECT_SOURCE_DIR}/apps/snarc/model_source.cpp
  ${PROJECT_SOURCE_DIR}/apps/snarc/tune_options.cpp
  ${CMAKE_BINARY_DIR}/apps/snarc/builtin_scenarios.cpp)
target_include_directories(snarc_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/apps/snarc
                                               ${PROJECT_SOURCE_DIR}/src/sim)
target_link_libraries(snarc_python PRIVATE snarc::io snarc::sim snarc::studies snarc::report snarc::tune)
# scenario_source.cpp reads --model files through apps/snarc/model_source.cpp (snarc::model).
if(TARGET snarc::model)
  target_link_libraries(snarc_python PRIVATE snarc::model)
  target_compile_definitions(snarc_python PRIVATE SNARC_APP_HAS_MODEL=1)
endif()
if(TARGET snarc::mujoco)
  target_compile_definitions(snarc_python PRIVATE SNARC_HAS_MUJOCO=1)
endif()
# builtin:<name> finds the bundled scenario files as the CLI does (apps/snarc/bundled.cpp).
target_compile_definitions(snarc_python PRIVATE SNARC_SOURCE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
set_target_properties(snarc_python PROPERTIES
  OUTPUT_NAME _snarc
  LIBRARY_OUTPUT_DIRECTORY ${SNARC_PY_DIR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
snarc_set_warnings(snarc_python)

# The pure-Python files next to the compiled module.
set(_py_files __init__.py plot.py _snarc.pyi py.typed)
set(_py_out)
foreach(f IN LISTS _py_files)
  add_custom_command(OUTPUT ${SNARC_PY_DIR}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/snarc/${f} ${SNARC_PY_DIR}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/snarc/${f})
  list(APPEND _py_out ${SNARC_PY_DIR}/${f})
endforeach()
add_custom_target(snarc_python_files ALL DEPENDS ${_py_out})
add_dependencies(snarc_python snarc_python_files)

if(SNARC_BUILD_TESTS)
  # Prints u of the C++ core for the bit-identity test.
  add_executable(snarc_py_reference tests/reference_controller.cpp)
  target_link_libraries(snarc_py_reference PRIVATE snarc::core)
  snarc_set_warnings(snarc_py_reference)

  set(_env
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
    "MPLBACKEND=Agg"
    "SNARC_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "SNARC_CLI=$<TARGET_FILE:snarc>"
    "SNARC_PY_REFERENCE=$<TARGET_FILE:snarc_py_reference>")
  add_test(NAME python.pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.pytest PROPERTIES ENVIRONMENT "${_env}")
  # The examples, shortened (each writes its figure into build/<preset>/python/examples/).
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/examples)
  set(_ex_paper_comparison --duration 8)
  set(_ex_custom_trajectory --duration 8)
  set(_ex_montecarlo_histogram --runs 4 --duration 8)
  set(_ex_sweep_heatmap --omega [0.5,1.5] --u-max [24,30] --duration 0.5)
  foreach(ex paper_comparison custom_trajectory montecarlo_histogram sweep_heatmap)
    add_test(NAME python.example.${ex}
      COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/${ex}.py ${_ex_${ex}}
              --out ${CMAKE_CURRENT_BINARY_DIR}/examples/${ex}.png)
    set_tests_properties(python.example.${ex} PROPERTIES ENVIRONMENT "${_env}")
  endforeach()
  # pip install into a fresh venv, reusing this build's compiled module (no C++ rebuild).
  add_test(NAME python.pip_install
    COMMAND ${CMAKE_COMMAND} -E env "SNARC_PREBUILT_MODULE=$<TARGET_FILE:snarc_python>"
            bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/pip_install.sh ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/pip-check)
  set_tests_properties(python.pip_install PROPERTIES TIMEOUT 300)
endif()
