# nf_archive: the session archive (SQLite through Qt SQL; the office archive on PostgreSQL): sessions, results, raw recordings and
# orientation jobs.
add_library(nf_archive STATIC
  archive.cpp archive.h
  archive_sync.cpp archive_sync.h
  column_values.cpp column_values.h
  dialect.cpp dialect.h
  file_inspection.cpp file_inspection.h
  job_records.cpp job_records.h
  logging.cpp logging.h
  office_archive.cpp
  office_sync_runner.cpp office_sync_runner.h
  office_uri.cpp office_uri.h
  owner_liveness.cpp owner_liveness.h
  records.cpp records.h
  result_from_find.cpp result_from_find.h
  result_uuid.cpp result_uuid.h
  schema.cpp schema.h
  session_query.cpp session_query.h
  sql_helpers.cpp sql_helpers.h)
target_include_directories(nf_archive PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_archive PUBLIC nf_survey nf_core Qt6::Core Qt6::Sql)
