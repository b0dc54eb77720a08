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

# nf_devices: the Qt side (QtCore + QtSerialPort, no widgets): the Turntable and Acquisition
# interfaces, the protocol drivers over a Link, serial and simulated links, the pty endpoint.
file(GLOB NF_DEVICES_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/link/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/client/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/simulated/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pty/*.cpp)
file(GLOB NF_DEVICES_HEADERS CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.h ${CMAKE_CURRENT_SOURCE_DIR}/link/*.h
  ${CMAKE_CURRENT_SOURCE_DIR}/client/*.h ${CMAKE_CURRENT_SOURCE_DIR}/simulated/*.h
  ${CMAKE_CURRENT_SOURCE_DIR}/pty/*.h)
if(TARGET nf_protocol AND TARGET nf_devicesim)
  add_library(nf_devices STATIC ${NF_DEVICES_SOURCES} ${NF_DEVICES_HEADERS})
  set_target_properties(nf_devices PROPERTIES AUTOMOC ON)
  target_include_directories(nf_devices PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(nf_devices PUBLIC nf_devicesim nf_protocol nf_core Qt6::Core Qt6::SerialPort util)
endif()
