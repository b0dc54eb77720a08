# app: entry points (northfinder-cli now; the GUI, session controller, archive and reports later).
add_subdirectory(cli)
