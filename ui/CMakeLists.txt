# nf_ui: Qt Widgets and Qt Charts only (windows, panels, plots, dialogs). No serial, SQL or
# physics here: the widgets bind to app/station and app/presentation and show what they compute.
add_library(nf_ui STATIC
  archive_browser.cpp archive_browser.h
  calibration_dialog.cpp calibration_dialog.h
  calibration_wizard.cpp calibration_wizard.h
  characterise_dialog.cpp characterise_dialog.h
  connection_dialog.cpp connection_dialog.h
  entry_text.cpp entry_text.h
  error_budget_view.cpp error_budget_view.h
  export_dialogs.cpp export_dialogs.h
  gnss_position_dialog.cpp gnss_position_dialog.h
  help_actions.cpp help_actions.h
  job_angle_field.cpp job_angle_field.h
  job_beta_dialog.cpp job_beta_dialog.h
  job_dock.cpp job_dock.h
  job_entry_dialog.cpp job_entry_dialog.h
  job_line_dialog.cpp job_line_dialog.h
  job_menu.cpp job_menu.h
  job_new_dialog.cpp job_new_dialog.h
  job_station_fields.cpp job_station_fields.h
  live_plots_panel.cpp live_plots_panel.h
  main_window.cpp main_window.h
  office_fields.cpp office_fields.h
  office_menu.cpp office_menu.h
  qa_light.cpp qa_light.h
  reprocess_dialog.cpp reprocess_dialog.h
  result_panel.cpp result_panel.h
  session_panel.cpp session_panel.h
  settings_dialog.cpp settings_dialog.h
  unit_labels.cpp unit_labels.h
  plot/charts_time_plot.cpp plot/charts_time_plot.h
  plot/decimate.cpp plot/decimate.h
  plot/time_plot.h
)
target_include_directories(nf_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_ui PUBLIC nf_station nf_presentation nf_settings Qt6::Widgets Qt6::Charts Qt6::Gui Qt6::Core)
target_compile_definitions(nf_ui PRIVATE NF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
