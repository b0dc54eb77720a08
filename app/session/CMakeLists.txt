# nf_session: the session controller (a state machine over the device interfaces; no widgets).
add_library(nf_session STATIC
  abort_and_wait.cpp
  abort_and_wait.h
  calibration_controller.cpp
  calibration_controller.h
  logging.cpp
  logging.h
  session_controller.cpp
  session_controller.h
  session_plan.h
  table_run.cpp
  table_run.h
  table_run_settings.h
  table_stopper.cpp
  table_stopper.h
)
set_target_properties(nf_session PROPERTIES AUTOMOC ON)
target_include_directories(nf_session PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_session PUBLIC nf_devices nf_core Qt6::Core)
