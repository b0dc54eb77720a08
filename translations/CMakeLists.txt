# translations: the catalogues of the GUI's texts (northfinder_zh_CN.ts, northfinder_en.ts,
# maintained with lupdate), compiled by lrelease into nf_translations, which embeds the .qm
# files under ":/i18n" for nf::op::applyLanguage (app/settings/translation_loader.h).
#
#   cmake --build <build> --target update_translations   # rescan the sources into the .ts files
# then translate in Linguist (or by hand) and rebuild. tests/translations checks the result.
include(${PROJECT_SOURCE_DIR}/cmake/translation_sources.cmake)

# Every target whose sources carry user-visible strings.
set(NF_TRANSLATED_TARGETS nf_ui nf_presentation nf_station nf_settings nf_report northfinder)
nf_absolute_sources(NF_TRANSLATED_SOURCES ${NF_TRANSLATED_TARGETS})

# Line numbers would change the .ts files on every edit of the sources; removed strings are
# dropped rather than kept as obsolete (the checker rejects obsolete entries).
set(NF_LUPDATE_OPTIONS -locations none -no-obsolete)
qt_add_lupdate(northfinder
  TS_FILES ${CMAKE_CURRENT_SOURCE_DIR}/northfinder_zh_CN.ts
  SOURCES ${NF_TRANSLATED_SOURCES}
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}
  OPTIONS ${NF_LUPDATE_OPTIONS})
# English is the source language: its catalogue only holds the plural forms ("%n sample(s)").
qt_add_lupdate(northfinder_en
  TS_FILES ${CMAKE_CURRENT_SOURCE_DIR}/northfinder_en.ts
  SOURCES ${NF_TRANSLATED_SOURCES}
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}
  OPTIONS ${NF_LUPDATE_OPTIONS} -pluralonly)

# The same scan for the translation check (tests/translations), as an lupdate list file.
list(TRANSFORM NF_TRANSLATED_SOURCES APPEND "\n" OUTPUT_VARIABLE lst_lines)
list(JOIN lst_lines "" lst_content)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/lupdate_sources.lst
     CONTENT "-I${PROJECT_SOURCE_DIR}\n${lst_content}")

add_library(nf_translations OBJECT)
qt_add_lrelease(nf_translations
  TS_FILES ${CMAKE_CURRENT_SOURCE_DIR}/northfinder_en.ts ${CMAKE_CURRENT_SOURCE_DIR}/northfinder_zh_CN.ts
  QM_FILES_OUTPUT_VARIABLE NF_QM_FILES)
qt_add_resources(nf_translations "nf_translations" PREFIX "/i18n" BASE ${CMAKE_CURRENT_BINARY_DIR}
                 FILES ${NF_QM_FILES})
target_link_libraries(nf_translations PUBLIC Qt6::Core)


# Also installed as files, for translators' tools and distributions that look there.
install(FILES ${NF_QM_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/northfinder/translations)
