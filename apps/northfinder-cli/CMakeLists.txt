# northfinder-cli: the headless command line; the commands are in app/cli (nf_cli).
add_executable(northfinder-cli main.cpp)
target_link_libraries(northfinder-cli PRIVATE nf_cli nf_translations)
target_compile_definitions(northfinder-cli PRIVATE NF_VERSION="${PROJECT_VERSION}")
