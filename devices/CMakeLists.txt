# devices: turntable and acquisition-board interfaces, wire codecs, serial and simulated drivers
# (QtCore + QtSerialPort, no widgets).
#
# nf_protocol: the wire formats of docs/protocol.md as plain C++ (no Qt), so that the codecs
# are fuzzed and benchmarked on their own; nf_devicesim: Qt-free device models (simulated
# turntable controller, acquisition board) that the simulated backend and the pty emulator share.
file(GLOB NF_PROTOCOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/protocol/*.cpp)
if(NF_PROTOCOL_SOURCES)
  add_library(nf_protocol STATIC ${NF_PROTOCOL_SOURCES})
  target_include_directories(nf_protocol PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(nf_protocol PUBLIC nf_core)
endif()

file(GLOB NF_DEVICESIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp)
if(NF_DEVICESIM_SOURCES)
  add_library(nf_devicesim STATIC ${NF_DEVICESIM_SOURCES})
  target_include_directories(nf_devicesim PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(nf_devicesim PUBLIC nf_protocol nf_core)
endif()
