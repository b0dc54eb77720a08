# nf_presentation: what the screens show, computed without widgets: the live signals and their
# sliding buffers (the plots' data), the archive's table model, angle text, quality lights,
# the session planner, the error budget's inputs and the orientation job's view.
add_library(nf_presentation STATIC
  angle_text.cpp angle_text.h
  budget_inputs.cpp budget_inputs.h
  date_range.cpp date_range.h
  job_view.cpp job_view.h
  live_signals.cpp live_signals.h
  planning.cpp planning.h
  quality.cpp quality.h
  quality_of_record.cpp quality_of_record.h
  session_table_model.cpp session_table_model.h
  sliding_buffer.h
)
target_include_directories(nf_presentation PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_presentation PUBLIC nf_survey nf_report nf_archive nf_session nf_devices nf_core Qt6::Gui Qt6::Core)
