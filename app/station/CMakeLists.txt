# nf_station: stations and runs: the Station (devices, session, archive recording), the
# calibration run, the one recorder of a run into the archive (SessionRecorder,
# sessionRecordOf), reprocessing of archived sessions, calibration loading, the simulator's
# presets, the archive browser's detail loader and the gyro characterisation (Allan deviation
# of recordings, for the CLI and the GUI), and the orientation job (OrientationJob: the job
# the CLI and the GUI edit, saved in the archive; station positions and γ through geodesy).
add_library(nf_station STATIC
  calibration_loader.cpp calibration_loader.h
  calibration_run.cpp calibration_run.h
  connection_probe.cpp connection_probe.h
  gyro_characterisation.cpp gyro_characterisation.h
  logging.cpp logging.h
  orientation_job.cpp orientation_job.h
  reprocess.cpp reprocess.h
  session_record.cpp session_record.h
  session_recorder.cpp session_recorder.h
  session_detail_loader.cpp session_detail_loader.h
  simulator_presets.cpp simulator_presets.h
  station.cpp station.h
  station_position.cpp station_position.h
)
target_include_directories(nf_station PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_station PUBLIC nf_geodesy nf_survey nf_presentation nf_report nf_archive nf_session nf_devices nf_core Qt6::Gui Qt6::Core)
