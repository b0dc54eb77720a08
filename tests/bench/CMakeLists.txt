# Google Benchmark programs for the hot paths; figures go to docs/performance.md.
foreach(name core_bench csv_read_bench decoder_bench)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE nf_core nf_protocol benchmark::benchmark benchmark::benchmark_main)
endforeach()
# Not a benchmark: prints the estimator's results bit for bit, to diff across a speed change.
add_executable(estimator_fingerprint estimator_fingerprint.cpp)
target_link_libraries(estimator_fingerprint PRIVATE nf_core)
target_compile_definitions(decoder_bench PRIVATE
  NF_EXAMPLE_PROFILE="${PROJECT_SOURCE_DIR}/resources/profiles/board-example-be.json")
