# nf_runs: recording a run on the table into the archive (one recorder for the station, the
# calibration wizard and the CLI), and the archive record of a run.
add_library(nf_runs STATIC
  logging.cpp
  logging.h
  session_record.cpp
  session_record.h
  session_recorder.cpp
  session_recorder.h
)
target_include_directories(nf_runs PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_runs PUBLIC nf_session nf_archive nf_core Qt6::Core)
