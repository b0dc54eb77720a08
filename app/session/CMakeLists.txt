# nf_session: the session and calibration controllers (state machines over the device
# interfaces; no widgets) and the mapping of their states to the archive's.
add_library(nf_session STATIC
  abort_and_wait.h
  archive_state.cpp archive_state.h
  calibration_controller.cpp calibration_controller.h
  session_controller.cpp session_controller.h
  session_plan.h
  table_stopper.cpp table_stopper.h
)
target_include_directories(nf_session PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_session PUBLIC nf_archive nf_devices nf_core Qt6::Core)
