# Extra sources of bench_control_step (included by bench/CMakeLists.txt with
# `name` = control_step): the PUMA 560 model generated at build time by this build
# tree's rtgen (cmake/RtgenRobotModel.cmake, shared with tests/model), the two
# variants of the step, KDL and Eigen. The KDL chain is built from the same robot
# file by tests/model/kdl_reference.hpp. Figures are quoted at -O2.
include(RtgenRobotModel)
find_package(orocos_kdl REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
rtgen_robot_model(NAME puma560 YAML plans/robots/puma560.yaml)
target_sources(bench_${name} PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/control_step_generated.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/control_step_kdl.cpp)
target_include_directories(bench_${name} PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/model ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(bench_${name} PRIVATE rtgen_model_puma560 rtgen_generator ${orocos_kdl_LIBRARIES} Eigen3::Eigen)
target_compile_options(bench_${name} PRIVATE -O2)
