# SIL bench tests (docs/sil.md): real processes, real Cyclone DDS on loopback
# (each test on its own domain), real ODE physics, the real generated firmware.
if(NOT TARGET rtgen_sil_link)
  return()
endif()

add_executable(rtgen_sil_firmware_tests firmware_link_test.cpp)
target_link_libraries(rtgen_sil_firmware_tests PRIVATE rtgen_sil_link GTest::gtest_main)
target_compile_options(rtgen_sil_firmware_tests PRIVATE ${RTGEN_GENERATOR_WARNINGS})
target_compile_definitions(rtgen_sil_firmware_tests PRIVATE
  RTGEN_SIL_DDS_CONFIG="${RTGEN_SIL_DDS_CONFIG}"
  RTGEN_SIL_FIRMWARE="$<TARGET_FILE:rtgen_sil_firmware_cell43_par>")
add_dependencies(rtgen_sil_firmware_tests rtgen_sil_firmware_cell43_par)
gtest_discover_tests(rtgen_sil_firmware_tests TEST_PREFIX sil. DISCOVERY_TIMEOUT 60)

foreach(part cell tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
