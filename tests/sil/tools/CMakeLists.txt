# Tests of the SIL event-log tools (hil_sim/tools/: sil_log, sil_summary,
# sil_timeline, make_fixture_log): Python unittest, standard library only.
# Generated fixture logs and PNGs are kept under <build>/tests/sil/tools/out/.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "sil tools tests: no Python 3 interpreter, not registered")
  return()
endif()

get_filename_component(SIL_TOOLS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../../hil_sim/tools" ABSOLUTE)

foreach(name log summary timeline)
  add_test(NAME sil.tools.${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_sil_${name}.py -v)
  set_tests_properties(sil.tools.${name} PROPERTIES
    ENVIRONMENT "SIL_TOOLS_DIR=${SIL_TOOLS_DIR};SIL_TOOLS_OUT=${CMAKE_CURRENT_BINARY_DIR}/out;PYTHONDONTWRITEBYTECODE=1"
    LABELS "sil;sil.tools"
    TIMEOUT 300)
endforeach()
