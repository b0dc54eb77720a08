# tests/translations (label "translations"): the .ts checker (on catalogues written by the test),
# the language loader, and — with NF_CHECK_TRANSLATIONS — the project's own .ts files.
option(NF_CHECK_TRANSLATIONS "Fail the tests when translations/*.ts is unfinished or out of date" ON)

add_library(nf_ts_audit STATIC ts_audit.cpp ts_audit.h)
target_link_libraries(nf_ts_audit PUBLIC Qt6::Core)

set(NF_TS_DIR ${PROJECT_SOURCE_DIR}/translations)

add_executable(ts_audit_test ts_audit_test.cpp)
target_link_libraries(ts_audit_test PRIVATE nf_ts_audit GTest::gtest GTest::gtest_main)
gtest_discover_tests(ts_audit_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS translations)

add_executable(translation_loader_test translation_loader_test.cpp)
target_link_libraries(translation_loader_test PRIVATE nf_settings nf_translations nf_ts_audit Qt6::Widgets GTest::gtest)
target_include_directories(translation_loader_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(translation_loader_test PRIVATE NF_TS_DIR="${NF_TS_DIR}"
                           NF_QM_DIR="${PROJECT_BINARY_DIR}/translations")
gtest_discover_tests(translation_loader_test DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS translations ENVIRONMENT QT_QPA_PLATFORM=offscreen)

if(NF_CHECK_TRANSLATIONS)
  add_executable(ts_files_test ts_files_test.cpp)
  target_link_libraries(ts_files_test PRIVATE nf_ts_audit GTest::gtest GTest::gtest_main)
  target_compile_definitions(ts_files_test PRIVATE NF_TS_DIR="${NF_TS_DIR}"
                             NF_LUPDATE="$<TARGET_FILE:Qt6::lupdate>"
                             NF_LUPDATE_LIST="${PROJECT_BINARY_DIR}/translations/lupdate_sources.lst")
  gtest_discover_tests(ts_files_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS translations)
endif()

# The PDF report in Chinese (pdftotext reads it back): nf_report with the catalogues and the loader.
add_executable(report_translation_test report_translation_test.cpp)
target_link_libraries(report_translation_test PRIVATE nf_report nf_settings nf_translations nf_ts_audit Qt6::Gui
                      GTest::gtest GTest::gtest_main)
target_include_directories(report_translation_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(report_translation_test PRIVATE NF_TS_DIR="${NF_TS_DIR}")
gtest_discover_tests(report_translation_test DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS translations ENVIRONMENT QT_QPA_PLATFORM=offscreen)
