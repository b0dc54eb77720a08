# core: the Qt-free numerical heart (units, parameters, simulator, estimator, recordings, analysis).
add_library(nf_core STATIC
  allan_deviation.cpp
  analysis.cpp
  atomic_file.cpp
  calibration_file.cpp
  calibration_fit.cpp
  checksum.cpp
  csv_fields.cpp
  epoch_builder.cpp
  error_budget.cpp
  estimator.cpp
  find_pipeline.cpp
  harmonic_curve_fit.cpp
  harmonic_series.cpp
  increment_guard.cpp
  json_document.cpp
  paper_turntable.cpp
  params.cpp
  printable_excerpt.cpp
  residuals.cpp
  result_quality.cpp
  reversal.cpp
  simulator.cpp
  simulator_flicker.cpp
  strict_number.cpp
  turntable_harmonics.cpp
  units.cpp
  # recordings: the .nfr binary format, CSV recordings and the header JSON
  recording/binary_recording.cpp
  recording/csv_recording.cpp
  recording/header_json.cpp
  recording/sample_record.cpp)
target_include_directories(nf_core PUBLIC ${PROJECT_SOURCE_DIR})
# omp simd pragmas only (no OpenMP runtime): lets the reductions of the estimator vectorise.
target_compile_options(nf_core PRIVATE -fopenmp-simd)
target_link_libraries(nf_core PUBLIC Eigen3::Eigen Threads::Threads PRIVATE nlohmann_json::nlohmann_json)
