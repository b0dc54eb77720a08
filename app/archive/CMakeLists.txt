# nf_archive: the session archive (SQLite through Qt SQL): sessions, results and raw recordings.
file(GLOB NF_ARCHIVE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB NF_ARCHIVE_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(nf_archive STATIC ${NF_ARCHIVE_SOURCES} ${NF_ARCHIVE_HEADERS})
target_include_directories(nf_archive PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_archive PUBLIC nf_core Qt6::Core Qt6::Sql)
