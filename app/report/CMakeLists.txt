# nf_report: PDF (QPdfWriter + QTextDocument; QtGui, no widgets), CSV and JSON exports; the
# orientation report of a job as PDF.
add_library(nf_report STATIC
  orientation_report.cpp orientation_report.h
  pdf_document.cpp pdf_document.h
  report.h report_pdf.cpp report_text.cpp)
target_include_directories(nf_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_report PUBLIC nf_archive nf_survey nf_core Qt6::Gui Qt6::Core)
