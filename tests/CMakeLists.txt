# tests: GoogleTest suites (one executable per *_test.cpp) and Google Benchmark programs.
include(GoogleTest)

function(nf_add_test_dir dir libs)
  set(extra_properties ${ARGN})
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  foreach(src IN LISTS test_sources)
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE ${libs} GTest::gtest GTest::gtest_main)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/support)
    target_compile_definitions(${name} PRIVATE NF_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                               NF_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
    add_dependencies(${name} northfinder-cli)  # the CLI tests run the executable
    if(NF_SANITIZE)
      target_compile_definitions(${name} PRIVATE NF_SANITIZED=1)
    endif()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${dir} ${extra_properties})
  endforeach()
endfunction()

nf_add_test_dir(core nf_core)
nf_add_test_dir(cli nf_core)
if(TARGET nf_devices)
  nf_add_test_dir(devices "nf_devices;nf_devicesim;nf_protocol;nf_core;Qt6::Core")
  # Real pseudo-terminals against `northfinder-cli emulate`, in real time: run alone.
  nf_add_test_dir(pty "nf_devices;nf_devicesim;nf_protocol;nf_core;Qt6::Core" RUN_SERIAL TRUE)
endif()
if(TARGET nf_report)
  nf_add_test_dir(report "nf_report;nf_archive;nf_core;Qt6::Gui;Qt6::Core")
endif()
if(TARGET nf_session)
  nf_add_test_dir(session "nf_session;nf_devices;nf_devicesim;nf_protocol;nf_core;Qt6::Core")
endif()
nf_add_test_dir(runs "nf_runs;nf_session;nf_archive;nf_core;Qt6::Core")
if(TARGET nf_operator)
  nf_add_test_dir(operator "nf_operator;nf_devicesim;nf_protocol;Qt6::Gui;Qt6::Core")
endif()
if(TARGET nf_ui)
  nf_add_test_dir(ui "nf_ui;nf_operator;nf_devicesim;nf_protocol;Qt6::Widgets;Qt6::Charts;Qt6::Test")
  # What the GUI costs in CPU and memory during a live session (real time): run alone.
  nf_add_test_dir(gui_perf "nf_ui;nf_operator;nf_devicesim;nf_protocol;Qt6::Widgets;Qt6::Charts" RUN_SERIAL TRUE)
  # The real window under an Xvfb the test starts (xcb platform): whole-process CPU and what
  # the screen shows (real time, CPU measured): run alone.
  nf_add_test_dir(gui_xcb "nf_ui;nf_operator;nf_devicesim;nf_protocol;Qt6::Widgets;Qt6::Charts" RUN_SERIAL TRUE)
endif()
# The layering of docs/design.md §5, on every source's includes.
add_test(NAME layering COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layering PROPERTIES LABELS layering)
# An archive the user cannot write is listed, shown and exported read-only (issue 12 D5).
add_test(NAME readonly_archive
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/readonly_archive_test.sh $<TARGET_FILE:northfinder-cli>)
set_tests_properties(readonly_archive PROPERTIES LABELS cli TIMEOUT 120)
# Timing-sensitive: run alone, after the CLI exists.
nf_add_test_dir(perf nf_core RUN_SERIAL TRUE)

if(NF_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(TARGET cli_test)
  target_link_libraries(cli_test PRIVATE nlohmann_json::nlohmann_json)
endif()
if(TARGET nf_archive)
  nf_add_test_dir(archive "nf_archive;nf_core;Qt6::Core;Qt6::Sql")
endif()

if(TARGET archive_cli_test)
  target_link_libraries(archive_cli_test PRIVATE Qt6::Core)
endif()

# Installation/packaging and translations: test set-ups of their own (scripts, a QApplication).
add_subdirectory(install)
add_subdirectory(translations)
if(TARGET hostile_output_cli_test)
  target_link_libraries(hostile_output_cli_test PRIVATE Qt6::Core)
endif()
if(TARGET archive_concurrency_cli_test)
  target_link_libraries(archive_concurrency_cli_test PRIVATE Qt6::Core)
endif()
