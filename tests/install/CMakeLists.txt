# tests/install (label "install"): cmake --install into a temporary prefix, the .deb built by
# CPack, and the embedded window icon. Each test works in its own temporary directory, so they
# run independently of each other and of the rest of the suite (they need the built programs).
add_test(NAME install_prefix
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
                 ${PROJECT_VERSION} ${CMAKE_INSTALL_BINDIR} ${CMAKE_INSTALL_DATADIR})
add_test(NAME install_deb
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh ${CMAKE_CPACK_COMMAND} ${PROJECT_BINARY_DIR}
                 ${PROJECT_VERSION})
set_tests_properties(install_prefix install_deb PROPERTIES LABELS install TIMEOUT 120)

add_executable(app_icon_test app_icon_test.cpp)
target_link_libraries(app_icon_test PRIVATE nf_resources Qt6::Gui GTest::gtest)
gtest_discover_tests(app_icon_test DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS install ENVIRONMENT QT_QPA_PLATFORM=offscreen)

# The package list of northfinder.sh is complete: every CMake package this build found comes
# from a listed Debian package or a hard dependency of one (recommends are not installed).
add_test(NAME package_closure
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package_closure_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(package_closure PROPERTIES LABELS install SKIP_RETURN_CODE 77 TIMEOUT 120)
