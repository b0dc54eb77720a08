# nf_operator: what the operator GUI needs, without widgets: the station (devices, session,
# archive recording), live signal buffers for the plots, the archive's table model,
# reprocessing and the calibration loader. The ui/ layer binds widgets to these.
file(GLOB NF_OPERATOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(nf_operator STATIC ${NF_OPERATOR_SOURCES})
set_target_properties(nf_operator PROPERTIES AUTOMOC ON)
target_include_directories(nf_operator PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_operator PUBLIC nf_runs nf_report nf_archive nf_session nf_devices nf_core Qt6::Gui Qt6::Core)
