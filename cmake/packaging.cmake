# CPack: `cpack -G DEB` in the build directory makes northfinder_<version>_<arch>.deb for
# Debian 12. Included last from the top-level CMakeLists.txt, after every install() rule.
set(NF_PACKAGE_MAINTAINER "North Finder maintainers <maintainers@northfinder.invalid>"
    CACHE STRING "Maintainer field of the .deb (name <email>)")

set(CPACK_PACKAGE_NAME northfinder)
set(CPACK_PACKAGE_VENDOR "North Finder project")
set(CPACK_PACKAGE_CONTACT "${NF_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_GENERATOR DEB)
set(CPACK_STRIP_FILES ON)
set(CPACK_SOURCE_GENERATOR TGZ)
set(CPACK_SOURCE_IGNORE_FILES "/\\\\.git/" "/build[^/]*/" "\\\\.swp$")

set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${NF_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# The extended description (CPack indents it); the synopsis line is the summary above.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "Drives the turntable and the gyro acquisition board over serial lines (or a built-in
physical simulator), runs timed north-finding sessions, compensates the turntable's periodic
angle-measurement error, and archives and reports every session (PDF, CSV, JSON).
Provides the operator GUI (northfinder, English and Simplified Chinese) and the command line
(northfinder-cli).")

# Qt's plugins are loaded at run time, so dpkg-shlibdeps cannot see them: the SQLite driver of
# the archive is listed by hand (the xcb platform plugin is in libqt6gui6 itself).
set(NF_DEB_PLUGIN_DEPENDS "libqt6sql6-sqlite (>= 6.4)")
find_program(NF_DPKG_SHLIBDEPS dpkg-shlibdeps)
if(NF_DPKG_SHLIBDEPS)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "${NF_DEB_PLUGIN_DEPENDS}")
else()
  # Without dpkg-dev: the Qt 6 and PROJ runtime libraries the executables link, by hand
  # (libproj25 brings proj-data, the EPSG registry the convergence needs).
  string(JOIN ", " CPACK_DEBIAN_PACKAGE_DEPENDS
         "libqt6core6 (>= 6.4)" "libqt6gui6 (>= 6.4)" "libqt6widgets6 (>= 6.4)"
         "libqt6charts6 (>= 6.4)" "libqt6serialport6 (>= 6.4)" "libqt6positioning6 (>= 6.4)" "libqt6sql6 (>= 6.4)"
         "libproj25 (>= 9.1)" "${NF_DEB_PLUGIN_DEPENDS}")
endif()
# CJK glyphs for the Chinese UI and PDF reports; Qt's own Chinese strings (standard buttons).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "fonts-noto-cjk, qt6-translations-l10n")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "qt6-wayland")

include(CPack)
