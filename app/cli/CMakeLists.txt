# northfinder-cli: the headless command line (simulate, find, analyze) over core/.
add_executable(northfinder-cli
  main.cpp
  cli_common.cpp
  cmd_simulate.cpp
  cmd_find.cpp
  cmd_analyze.cpp
)
target_link_libraries(northfinder-cli PRIVATE nf_core Qt6::Core)
target_compile_definitions(northfinder-cli PRIVATE NF_VERSION="${PROJECT_VERSION}")
