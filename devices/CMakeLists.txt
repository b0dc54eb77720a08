# devices: turntable and acquisition-board interfaces, wire codecs, serial and simulated drivers
# (QtCore + QtSerialPort, no widgets).
#
# nf_protocol: the wire formats of docs/protocol.md as plain C++ (no Qt), so that the codecs
# are fuzzed and benchmarked on their own; nf_devicesim: Qt-free device models (simulated
# turntable controller and its responder, acquisition board) that the simulated backend and
# the pty emulator share.
add_library(nf_protocol STATIC
  gnss/nmea.cpp gnss/nmea.h
  protocol/decoder_common.h
  protocol/frame_checksum.cpp protocol/frame_checksum.h
  protocol/frame_profile.cpp protocol/frame_profile.h
  protocol/profile_decoder.cpp protocol/profile_decoder.h
  protocol/profile_encoder.cpp protocol/profile_encoder.h
  protocol/gyro_decoder.cpp protocol/gyro_decoder.h
  protocol/gyro_frame.cpp protocol/gyro_frame.h
  protocol/turntable_line.cpp protocol/turntable_line.h)
target_include_directories(nf_protocol PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_protocol PUBLIC nf_core PRIVATE nlohmann_json::nlohmann_json)

add_library(nf_devicesim STATIC
  sim/board_engine.cpp sim/board_engine.h
  sim/simulated_world.cpp sim/simulated_world.h
  sim/turntable_model.cpp sim/turntable_model.h
  sim/turntable_responder.cpp sim/turntable_responder.h)
target_include_directories(nf_devicesim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_devicesim PUBLIC nf_protocol nf_core)

# nf_devices: the Qt side (QtCore + QtSerialPort + QtSerialBus + QtPositioning, no widgets): the
# Turntable, Acquisition and GnssReceiver interfaces, the protocol drivers over a Link, the
# Modbus RTU turntable driver and its turntable profiles, serial and
# simulated links, the NMEA receiver, the pty endpoint and the emulator that serves a
# simulated world (and a GNSS receiver) on ptys.
add_library(nf_devices STATIC
  acquisition.h turntable.h
  device_factory.cpp device_factory.h
  gyro_profile.cpp gyro_profile.h
  logging.cpp logging.h
  client/command_queue.h
  client/profile_acquisition.cpp client/profile_acquisition.h
  client/protocol_acquisition.cpp client/protocol_acquisition.h
  client/protocol_turntable.cpp client/protocol_turntable.h
  emulator/emulator.cpp emulator/emulator.h
  emulator/gnss_emulator.cpp emulator/gnss_emulator.h
  emulator/modbus_turntable_server.cpp emulator/modbus_turntable_server.h
  gnss/gnss_receiver.h
  gnss/nmea_gnss_receiver.cpp gnss/nmea_gnss_receiver.h
  link/link.h
  link/serial_link.cpp link/serial_link.h
  modbus/modbus_turntable.cpp modbus/modbus_turntable.h
  modbus/turntable_profile.cpp modbus/turntable_profile.h
  pty/pty_endpoint.cpp pty/pty_endpoint.h
  simulated/simulated_instrument.cpp simulated/simulated_instrument.h)
target_include_directories(nf_devices PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_devices PUBLIC nf_devicesim nf_protocol nf_core Qt6::Core Qt6::SerialPort Qt6::SerialBus Qt6::Positioning util)
