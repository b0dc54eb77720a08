# tests: GoogleTest suites (one executable per *_test.cpp, listed by name below) and Google
# Benchmark programs.
include(GoogleTest)

set(NF_ALL_TEST_SOURCES "")

# nf_add_tests(DIR LIBS LIBRARIES... TESTS NAMES... [RUNS_CLI] [PROPERTIES ...]): one executable
# per DIR/NAME.cpp, linked to LIBRARIES. RUNS_CLI: the test starts the northfinder-cli
# executable, so it is built first and its directory is passed in NF_BIN_DIR.
function(nf_add_tests dir)
  cmake_parse_arguments(PARSE_ARGV 1 arg "RUNS_CLI" "" "LIBS;TESTS;PROPERTIES")
  foreach(name IN LISTS arg_TESTS)
    set(src ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/${name}.cpp)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE ${arg_LIBS} GTest::gtest GTest::gtest_main)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/support)
    target_compile_definitions(${name} PRIVATE NF_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
    if(arg_RUNS_CLI)
      add_dependencies(${name} northfinder-cli)
      target_compile_definitions(${name} PRIVATE NF_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
    endif()
    if(NF_SANITIZE)
      target_compile_definitions(${name} PRIVATE NF_SANITIZED=1)
    endif()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${dir} ${arg_PROPERTIES})
    list(APPEND NF_ALL_TEST_SOURCES ${src})
  endforeach()
  set(NF_ALL_TEST_SOURCES ${NF_ALL_TEST_SOURCES} PARENT_SCOPE)
endfunction()

nf_add_tests(core LIBS nf_core TESTS
  allan_deviation_test analysis_test calibration_file_test calibration_fit_test checksum_test
  csv_fields_test epoch_builder_test error_budget_test estimator_encoder_test estimator_test
  fast_trig_test harmonic_curve_fit_test harmonic_series_test increment_guard_test
  instrument_json_test params_test printable_excerpt_test recording_binary_test
  recording_csv_test recording_mutation_test residuals_test result_quality_test
  sample_record_test simulator_test strict_number_test turntable_harmonics_test units_test)
nf_add_tests(geodesy LIBS nf_geodesy PROJ::proj TESTS grid_system_test)
# The orientation job (survey/): formulas, σ, procedure, tolerances, files and exports.
nf_add_tests(survey LIBS nf_survey nf_core nlohmann_json::nlohmann_json Qt6::Core TESTS
  azimuth_chain_test instrument_constant_test job_json_test procedure_test report_export_test
  simulated_job_test tolerance_test)
# `job` on the simulator: the whole job, its deliverables and every bad entry.
nf_add_tests(cli RUNS_CLI LIBS Qt6::Core TESTS job_cli_test)
nf_add_tests(cli RUNS_CLI LIBS nf_core nlohmann_json::nlohmann_json Qt6::Core TESTS
  archive_cli_test archive_concurrency_cli_test calibrate_cli_test cli_test hostile_output_cli_test)
nf_add_tests(devices LIBS nf_devices nf_devicesim nf_protocol nf_core Qt6::Core TESTS
  gyro_decoder_test gyro_frame_test protocol_drivers_test simulated_backend_test
  turntable_line_test turntable_model_test turntable_responder_test)
# Turntable profiles (parser, register encoding) and the Modbus RTU turntable against Qt's
# Modbus server on real ptys (`northfinder-cli emulate --turntable-modbus`): run alone.
nf_add_tests(devices LIBS nf_devices nf_devicesim nf_protocol nf_core Qt6::Core TESTS modbus_profile_test)
nf_add_tests(devices RUNS_CLI LIBS nf_devices nf_devicesim nf_protocol nf_core Qt6::Core TESTS
  modbus_pty_test PROPERTIES RUN_SERIAL TRUE)
# find, calibrate and monitor with a frame profile and a turntable profile over the emulator's ptys.
nf_add_tests(devices RUNS_CLI LIBS Qt6::Core TESTS profile_cli_pty_test PROPERTIES RUN_SERIAL TRUE)
nf_add_tests(devices LIBS nf_devices nf_protocol nf_core Qt6::Core TESTS nmea_test nmea_gnss_receiver_test)
# Acquisition-board frame profiles: checksums, validation, the profile-driven decoder, fuzzing.
nf_add_tests(devices LIBS nf_devicesim nf_protocol nf_core nlohmann_json::nlohmann_json TESTS
  frame_profile_test frame_decoder_test frame_fuzz_test)
# Writes tests/data/board-example-be.{bin,csv} from the simulator (run by hand, output committed).
add_executable(frame_example_recording devices/frame_example_recording.cpp)
target_link_libraries(frame_example_recording PRIVATE nf_protocol nf_core)
# Real pseudo-terminals against `northfinder-cli emulate`, in real time: run alone.
nf_add_tests(pty RUNS_CLI LIBS nf_devices nf_devicesim nf_protocol nf_core Qt6::Core
  TESTS emulator_test pty_end_to_end_test PROPERTIES RUN_SERIAL TRUE)
nf_add_tests(pty RUNS_CLI LIBS Qt6::Core TESTS gnss_position_pty_test PROPERTIES RUN_SERIAL TRUE)
# A whole orientation job over the emulator's serial links and GNSS port.
nf_add_tests(pty RUNS_CLI LIBS Qt6::Core TESTS job_pty_test PROPERTIES RUN_SERIAL TRUE)
nf_add_tests(pty LIBS nf_devices nf_protocol nf_core Qt6::Core TESTS gnss_emulator_test PROPERTIES RUN_SERIAL TRUE)
nf_add_tests(report LIBS nf_report nf_archive nf_core Qt6::Gui Qt6::Core TESTS report_test)
nf_add_tests(report LIBS nf_report nf_settings nf_translations nf_survey Qt6::Gui Qt6::Core TESTS orientation_report_test)
nf_add_tests(session LIBS nf_session nf_devices nf_devicesim nf_protocol nf_core Qt6::Core TESTS
  calibration_controller_test session_controller_test table_safety_test)
nf_add_tests(presentation LIBS nf_presentation nf_devicesim nf_protocol Qt6::Gui Qt6::Core TESTS
  characterised_budget_test date_range_test live_signals_test quality_of_record_test quality_test session_table_model_test)
nf_add_tests(station LIBS nf_station nf_settings nf_devicesim nf_protocol Qt6::Test Qt6::Gui Qt6::Core TESTS
  archived_characterisation_test calibration_loader_test gyro_characterisation_test reprocess_fallback_test
  reprocess_test session_detail_loader_test session_recorder_test station_test orientation_job_test
  orientation_job_kill_test)
# The device profiles archived with a session, over the emulator's ptys: run alone.
nf_add_tests(station RUNS_CLI LIBS nf_station nf_devicesim nf_protocol Qt6::Gui Qt6::Core TESTS station_profiles_test
  PROPERTIES RUN_SERIAL TRUE)
nf_add_tests(settings LIBS nf_settings Qt6::Core TESTS app_settings_test stored_characterisation_test)
set(NF_GUI_TEST_LIBS nf_ui nf_station nf_settings nf_devicesim nf_protocol Qt6::Widgets Qt6::Charts)
nf_add_tests(ui LIBS ${NF_GUI_TEST_LIBS} nf_translations Qt6::Test TESTS
  archive_browser_test calibration_dialog_test calibration_wizard_test characterise_dialog_test
  error_budget_view_test
  main_window_test main_window_translation_test plot_test result_panel_test settings_dialog_test
  connection_dialog_test)
nf_add_tests(ui LIBS ${NF_GUI_TEST_LIBS} Qt6::Test TESTS gnss_position_dialog_test)
# File > Office archive and the office fields of the settings dialog, against the throwaway server.
nf_add_tests(ui LIBS ${NF_GUI_TEST_LIBS} Qt6::Sql Qt6::Test TESTS office_menu_test)
# The orientation job in the GUI: its view model, dock, dialogs and a simulated 3-2-3 job.
nf_add_tests(ui LIBS ${NF_GUI_TEST_LIBS} Qt6::Test TESTS job_dialogs_test job_dock_test job_gui_test job_view_test)
# What the GUI costs in CPU and memory during a live session (real time): run alone.
nf_add_tests(gui_perf LIBS ${NF_GUI_TEST_LIBS} TESTS
  archive_load_responsiveness_test gui_perf_test PROPERTIES RUN_SERIAL TRUE)
# The real window under an Xvfb the test starts (xcb platform): whole-process CPU and what
# the screen shows (real time, CPU measured): run alone.
nf_add_tests(gui_xcb LIBS ${NF_GUI_TEST_LIBS} TESTS gui_xcb_test PROPERTIES RUN_SERIAL TRUE)
nf_add_tests(archive LIBS nf_archive nf_core Qt6::Core Qt6::Sql TESTS
  archive_bench_test archive_kill_test archive_refusal_test archive_test job_records_test result_uuid_test)
# The archive browser's server-side filters, sorts and pages, and schema step 3 (its indexes).
nf_add_tests(archive LIBS nf_archive nf_core Qt6::Core Qt6::Sql TESTS session_query_test)
# The archive browser's list over 100 000 sessions, timed: run alone.
nf_add_tests(presentation LIBS nf_presentation Qt6::Core TESTS session_table_speed_test PROPERTIES RUN_SERIAL TRUE)
# The office archive (PostgreSQL): against a throwaway server of the test binary's own
# (tests/support/pg_server.h), which the tests skip, naming the package, when it is missing.
nf_add_tests(archive LIBS nf_archive nf_core Qt6::Core Qt6::Sql TESTS office_archive_test office_uri_test)
nf_add_tests(archive RUNS_CLI LIBS nf_archive nf_core Qt6::Core Qt6::Sql TESTS archive_push_pull_test)
# Pushing a one-hour session (3.6 M samples) to the throwaway server: run alone (it measures).
nf_add_tests(archive LIBS nf_archive nf_core Qt6::Core Qt6::Sql TESTS office_push_bench_test PROPERTIES RUN_SERIAL TRUE)
# The archive browser's list over 100 000 sessions on the throwaway server, timed: run alone.
nf_add_tests(archive LIBS nf_presentation nf_archive nf_core Qt6::Core Qt6::Sql TESTS office_browser_speed_test
  PROPERTIES RUN_SERIAL TRUE)
# Timing-sensitive: run alone, after the CLI exists.
nf_add_tests(perf RUNS_CLI LIBS nf_core TESTS find_csv_process_test PROPERTIES RUN_SERIAL TRUE)

# Every *_test.cpp is listed above: a test file added without its line would silently not run.
file(GLOB_RECURSE nf_test_files_on_disk ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(file IN LISTS nf_test_files_on_disk)
  if(NOT file IN_LIST NF_ALL_TEST_SOURCES AND NOT file MATCHES "/translations/|/install/")
    message(FATAL_ERROR "tests/CMakeLists.txt does not list ${file}")
  endif()
endforeach()

# The layering of docs/design.md §5, on every source's includes.
add_test(NAME layering COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layering PROPERTIES LABELS layering)
# An archive the user cannot write is listed, shown and exported read-only (issue 12 D5).
add_test(NAME readonly_archive
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/readonly_archive_test.sh $<TARGET_FILE:northfinder-cli>)
set_tests_properties(readonly_archive PROPERTIES LABELS cli TIMEOUT 120)

if(NF_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# Installation/packaging and translations: test set-ups of their own (scripts, a QApplication).
add_subdirectory(install)
add_subdirectory(translations)
