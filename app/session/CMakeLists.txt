# nf_session: the session controller (a state machine over the device interfaces; no widgets).
file(GLOB NF_SESSION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(nf_session STATIC ${NF_SESSION_SOURCES})
set_target_properties(nf_session PROPERTIES AUTOMOC ON)
target_include_directories(nf_session PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_session PUBLIC nf_devices nf_core Qt6::Core)
