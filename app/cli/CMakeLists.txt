# northfinder-cli: the headless command line (simulate, find, analyze, emulate, monitor).
add_executable(northfinder-cli
  main.cpp
  cli_common.cpp
  cmd_simulate.cpp
  cmd_find.cpp
  cmd_find_live.cpp
  cmd_analyze.cpp
  cmd_emulate.cpp
  cmd_monitor.cpp
  cmd_archive.cpp
  cmd_calibrate.cpp
  cmd_characterize.cpp
  archive_store.cpp
  live_loop.cpp
)
target_link_libraries(northfinder-cli PRIVATE nf_runs nf_operator nf_report nf_archive nf_session nf_devices nf_core Qt6::Gui Qt6::Core)
target_compile_definitions(northfinder-cli PRIVATE NF_VERSION="${PROJECT_VERSION}")
