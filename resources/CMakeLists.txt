# nf_resources: the application icon (SVG source, PNG sizes rendered from it in the build) as Qt
# resources for the window icon, plus the files installed for the desktop: the .desktop entry
# and the hicolor icons. An OBJECT library, so the resources' static initialisers are linked
# into whatever uses it.
find_package(Qt6 6.4 REQUIRED COMPONENTS Svg)

# The hicolor sizes desktops look for; 256 is the largest a .deb usually ships next to the SVG.
set(NF_ICON_SIZES 16 22 24 32 48 64 128 256)
set(NF_ICON_SVG ${CMAKE_CURRENT_SOURCE_DIR}/icons/northfinder.svg)
set(NF_ICON_DIR ${CMAKE_CURRENT_BINARY_DIR}/icons)

# Build-time tool only (never installed): renders the SVG with Qt SVG.
add_executable(nf_render_icon tools/render_icon.cpp)
target_link_libraries(nf_render_icon PRIVATE Qt6::Svg Qt6::Gui Qt6::Core)

set(NF_ICON_PNGS "")
foreach(size IN LISTS NF_ICON_SIZES)
  list(APPEND NF_ICON_PNGS ${NF_ICON_DIR}/${size}x${size}/apps/northfinder.png)
endforeach()
# No display is needed (QImage + QPainter); a sanitizer build must not fail on Qt's
# process-lifetime allocations.
add_custom_command(OUTPUT ${NF_ICON_PNGS}
  COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen ASAN_OPTIONS=detect_leaks=0
          $<TARGET_FILE:nf_render_icon> ${NF_ICON_SVG} ${NF_ICON_DIR} ${NF_ICON_SIZES}
  DEPENDS nf_render_icon ${NF_ICON_SVG}
  COMMENT "Rendering the application icon to ${NF_ICON_SIZES} px"
  VERBATIM)

add_library(nf_resources OBJECT app_icon.cpp app_icon.h)
target_include_directories(nf_resources PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_resources PUBLIC Qt6::Gui Qt6::Core)
qt_add_resources(nf_resources "nf_icons" PREFIX "/icons" BASE ${NF_ICON_DIR} FILES ${NF_ICON_PNGS})


install(FILES northfinder.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${NF_ICON_SVG} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(DIRECTORY ${NF_ICON_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor
        FILES_MATCHING PATTERN "northfinder.png")
# The turntable profiles shipped as examples (docs/devices.md, "Writing a turntable profile").
install(FILES profiles/turntable-nf-servo.json profiles/turntable-float-rpm.json
        DESTINATION ${CMAKE_INSTALL_DATADIR}/northfinder/profiles)
