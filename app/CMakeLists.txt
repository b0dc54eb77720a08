# app: the application layer without widgets (session controller, archive, reports) and the
# entry points (northfinder-cli, the northfinder GUI).
add_subdirectory(session)
add_subdirectory(archive)
add_subdirectory(report)
add_subdirectory(runs)
add_subdirectory(cli)
add_subdirectory(operator)
add_subdirectory(gui)
