# app: the application layer without widgets (session controller, archive, reports) and the
# entry points (northfinder-cli; the GUI later).
add_subdirectory(session)
add_subdirectory(archive)
add_subdirectory(report)
add_subdirectory(cli)
