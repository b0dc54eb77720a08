# app: entry points (northfinder-cli now; the GUI, session controller, archive and reports later).
if(TARGET nf_devices)
  add_subdirectory(session)
endif()
add_subdirectory(cli)
