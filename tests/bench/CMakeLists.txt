# Google Benchmark programs for the hot paths; figures go to docs/performance.md.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src IN LISTS bench_sources)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE nf_core $<TARGET_NAME_IF_EXISTS:nf_protocol> benchmark::benchmark benchmark::benchmark_main)
endforeach()
