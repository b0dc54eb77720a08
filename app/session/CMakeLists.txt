# nf_session: the table run (spin-up, settling, reversal, spin-down, abort, faults) and the
# session and calibration controllers on it (state machines over the device interfaces; no
# widgets), and the mapping of their states to the archive's.
add_library(nf_session STATIC
  abort_and_wait.cpp abort_and_wait.h
  archive_state.cpp archive_state.h
  calibration_controller.cpp calibration_controller.h
  logging.cpp logging.h
  session_controller.cpp session_controller.h
  session_plan.h
  table_run.cpp table_run.h
  table_run_settings.h
  table_stopper.cpp table_stopper.h
)
target_include_directories(nf_session PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_session PUBLIC nf_archive nf_devices nf_core Qt6::Core)
