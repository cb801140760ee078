# bench_sil_cell_step: one ODE step of the §4.3 SIL cell, arms on the generated
# model's gravity + PD.
if(TARGET rtgen_sil_cell)
  include(RtgenRobotModel)
  rtgen_robot_model(NAME puma560 YAML plans/robots/puma560.yaml)
  target_link_libraries(bench_${name} PRIVATE rtgen_sil_cell rtgen_model_puma560)
  target_compile_features(bench_${name} PRIVATE cxx_std_20)
endif()
