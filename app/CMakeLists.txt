# app: the application layer without widgets, one library a concern (docs/design.md §5).
# The entry points live in apps/.
add_subdirectory(session)
add_subdirectory(archive)
add_subdirectory(report)
add_subdirectory(presentation)
add_subdirectory(station)
add_subdirectory(settings)
add_subdirectory(cli)
