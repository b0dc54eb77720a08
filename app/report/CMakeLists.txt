# nf_report: PDF (QPdfWriter + QTextDocument; QtGui, no widgets), CSV and JSON exports.
file(GLOB NF_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(nf_report STATIC ${NF_REPORT_SOURCES})
target_include_directories(nf_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_report PUBLIC nf_archive nf_core Qt6::Gui Qt6::Core)
