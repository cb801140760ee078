# bench_sil_link: the SIL link's DDS round trip (real processes, loopback).
if(TARGET rtgen_sil_link)
  target_link_libraries(bench_${name} PRIVATE rtgen_sil_link)
  target_compile_definitions(bench_${name} PRIVATE RTGEN_SIL_DDS_CONFIG="${RTGEN_SIL_DDS_CONFIG}")
endif()
