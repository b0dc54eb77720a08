# northfinder: the operator GUI. main() builds the settings and the station and shows the main
# window of ui/ over them.
add_executable(northfinder main.cpp)
target_link_libraries(northfinder PRIVATE nf_ui nf_station nf_settings nf_resources nf_translations Qt6::Widgets)
target_compile_definitions(northfinder PRIVATE NF_VERSION="${PROJECT_VERSION}")
