# nf_ui: Qt Widgets and Qt Charts only (windows, panels, plots, dialogs). No serial, SQL or
# physics here: the widgets bind to app/operator and show what it computes.
file(GLOB_RECURSE NF_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(nf_ui STATIC ${NF_UI_SOURCES})
set_target_properties(nf_ui PROPERTIES AUTOMOC ON)
target_include_directories(nf_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_ui PUBLIC nf_operator Qt6::Widgets Qt6::Charts Qt6::Gui Qt6::Core)
target_compile_definitions(nf_ui PRIVATE NF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
