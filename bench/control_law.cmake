# Extra sources of bench_control_law (included by bench/CMakeLists.txt with
# `name` = control_law): the cell43 application that tests/runtime generates with
# --control at build time and compiles with the embedded flags
# (rtgen_rt_app_cell43_control, RelWithDebInfo: -O2), and the activity rig of
# tests/runtime/support. Without the runtime tests there is no such library: the
# benchmark is then left out of the default build.
if(TARGET rtgen_rt_app_cell43_control)
  target_sources(bench_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/control_law.cpp)
  target_include_directories(bench_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/runtime/support)
  target_link_libraries(bench_${name} PRIVATE rtgen_rt_app_cell43_control)
  target_compile_options(bench_${name} PRIVATE -O2)
else()
  set_target_properties(bench_${name} PROPERTIES EXCLUDE_FROM_ALL TRUE)
endif()
