# nf_cli: the commands of northfinder-cli (simulate, find, analyze, emulate, monitor, archive,
# calibrate, characterize, convergence, position, job); apps/northfinder-cli holds its main().
add_library(nf_cli STATIC
  archive_store.cpp archive_store.h
  cli_common.cpp cli_common.h
  cmd_analyze.cpp
  cmd_archive.cpp
  cmd_archive_sync.cpp
  cmd_calibrate.cpp
  cmd_characterize.cpp
  cmd_convergence.cpp
  cmd_emulate.cpp
  cmd_find.cpp
  cmd_find_live.cpp
  cmd_job.cpp
  cmd_job_common.cpp cmd_job_common.h
  cmd_job_report.cpp
  cmd_job_run.cpp
  cmd_monitor.cpp
  cmd_position.cpp
  cmd_simulate.cpp
  commands.h
  find_run.h
  gnss_fix.h
  live_loop.cpp live_loop.h
  turntable_monitor.cpp turntable_monitor.h
)
target_include_directories(nf_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_cli PUBLIC nf_geodesy nf_station nf_settings nf_report nf_archive nf_session nf_devices nf_core Qt6::Gui Qt6::Core)
target_compile_definitions(nf_cli PRIVATE NF_VERSION="${PROJECT_VERSION}")
