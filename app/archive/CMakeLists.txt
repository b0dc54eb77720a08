# nf_archive: the session archive (SQLite through Qt SQL): sessions, results, raw recordings and
# orientation jobs.
add_library(nf_archive STATIC
  archive.cpp archive.h
  column_values.cpp column_values.h
  file_inspection.cpp file_inspection.h
  job_records.cpp job_records.h
  logging.cpp logging.h
  owner_liveness.cpp owner_liveness.h
  records.cpp records.h
  result_from_find.cpp result_from_find.h
  schema.cpp schema.h
  session_query.cpp session_query.h
  sql_helpers.cpp sql_helpers.h)
target_include_directories(nf_archive PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_archive PUBLIC nf_survey nf_core Qt6::Core Qt6::Sql)
