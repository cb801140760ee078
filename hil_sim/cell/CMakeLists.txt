# rtgen_sil_cell: the ODE model of a robot cell for the SIL bench
# (docs/sil-cell.md). Ordinary C++20 with exceptions; reads the task spec and the
# robot models with the generator's own loaders (rtgen_spec, rtgen_yaml) and speaks the HAL
# records of target_runtime (rtgen_rt headers).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(rtgen_sil_cell STATIC
  src/cell_arms.cpp
  src/cell_assembly.cpp
  src/cell_belts.cpp
  src/cell_contacts.cpp
  src/cell_faults.cpp
  src/cell_fixtures.cpp
  src/cell_model.cpp
  src/cell_model_impl.cpp
  src/cell_parts.cpp
  src/cell_sensors.cpp
  src/cell_spec_loader.cpp
  src/dh_chain.cpp
  src/inertia_regularisation.cpp
  src/ode_arm.cpp
  src/ode_library.cpp)
target_include_directories(rtgen_sil_cell PUBLIC include PRIVATE src)
target_compile_features(rtgen_sil_cell PUBLIC cxx_std_20)
target_compile_options(rtgen_sil_cell PRIVATE ${RTGEN_GENERATOR_WARNINGS})
target_link_libraries(rtgen_sil_cell
  PUBLIC rtgen_rt
  PRIVATE rtgen_spec rtgen_yaml PkgConfig::ODE Eigen3::Eigen yaml-cpp)
# For the cell's own tests (tests/sil/cell/), which check the private pieces too.
set(RTGEN_SIL_CELL_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src CACHE INTERNAL "rtgen_sil_cell private headers")
