# What `cmake --install` puts where (GNUInstallDirs): the two executables here; the .desktop
# entry and the icons in resources/, the .qm catalogues in translations/.
install(TARGETS northfinder northfinder-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The user manual and its screenshots, for Help ▸ Manual.
install(FILES docs/manual.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/northfinder)
install(DIRECTORY docs/screenshots DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/northfinder)
