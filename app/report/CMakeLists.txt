# nf_report: PDF (QPdfWriter + QTextDocument; QtGui, no widgets), CSV and JSON exports.
add_library(nf_report STATIC report.h report_pdf.cpp report_text.cpp)
target_include_directories(nf_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_report PUBLIC nf_archive nf_core Qt6::Gui Qt6::Core)
