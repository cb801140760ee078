# Extra sources of bench_control_law (included by bench/CMakeLists.txt with
# `name` = control_law): the cell43 application generated with --control at build
# time by this build tree's rtgen (the same command as tests/runtime), compiled at
# -O2 with the embedded flags, on target_runtime.
set(law_out ${CMAKE_CURRENT_BINARY_DIR}/generated/cell43_control)
set(law_sources ${law_out}/cell43_par_automaton.cpp ${law_out}/cell43_par_control.cpp ${law_out}/puma560_model.cpp)
add_custom_command(
  OUTPUT ${law_sources} ${law_out}/cell43_par_application.hpp
  COMMAND $<TARGET_FILE:rtgen> build plans/cell43/par.tf --tasks plans/cell43/tasks.yaml --control -o ${law_out}
  DEPENDS rtgen ${PROJECT_SOURCE_DIR}/plans/cell43/par.tf ${PROJECT_SOURCE_DIR}/plans/cell43/tasks.yaml
          ${PROJECT_SOURCE_DIR}/plans/robots/puma560.yaml
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "rtgen build --control plans/cell43/par.tf (bench_control_law)"
  VERBATIM)
add_library(bench_control_law_app STATIC ${law_sources} ${CMAKE_CURRENT_SOURCE_DIR}/control_law.cpp)
target_include_directories(bench_control_law_app PUBLIC ${law_out} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bench_control_law_app PUBLIC rtgen_rt)
set_target_properties(bench_control_law_app PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(bench_control_law_app PRIVATE ${RTGEN_EMBEDDED_FLAGS} -O2)
target_link_libraries(bench_${name} PRIVATE bench_control_law_app)
target_compile_options(bench_${name} PRIVATE -O2)
