# survey: the Qt-free orientation job (stations, lines, runs, instrument constant, grid azimuth,
# tolerances) and its exports (job JSON, report JSON/CSV, GNU Gama XML).
add_library(nf_survey STATIC
  azimuth_chain.cpp
  circular.cpp
  instrument_constant.cpp
  job.cpp
  job_json.cpp
  gama_xml.cpp
  procedure.cpp
  project_units.cpp
  reduction.cpp
  report_data.cpp
  tolerances.cpp)
target_include_directories(nf_survey PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_survey PUBLIC nf_core nlohmann_json::nlohmann_json)
