# Install layout and the Debian package (CPack), included once at the end of the top-level
# CMakeLists.txt. The layout is the one every part agrees on (notes: common brief):
#   bin/rotlab, bin/rotlab-serve, bin/rotlab-gui
#   share/rotlab/lessons/...            (the shipped lesson, found from ../share/rotlab)
#   share/rotlab/examples/exercises/... (exercise file and class answers of the README)
#   share/applications/rotlab.desktop, share/icons/hicolor/{scalable,256x256}/apps/rotlab.*
#   share/man/man1/rotlab.1, share/doc/rotlab/README.md
# The project libraries are static, and every shared library comes from a system directory,
# so the installed binaries carry no RPATH at all (tests/install checks that with readelf).

set(ROTLAB_DATA_DESTINATION ${CMAKE_INSTALL_DATADIR}/rotlab)

# The shipped lesson, lessons/lecture.md.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/lessons/ DESTINATION ${ROTLAB_DATA_DESTINATION}/lessons OPTIONAL)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/exercises/ DESTINATION ${ROTLAB_DATA_DESTINATION}/examples/exercises)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
# The README shows docs/screenshot.png by a relative link: keep it next to it.
install(FILES ${PROJECT_SOURCE_DIR}/docs/screenshot.png DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs OPTIONAL)
# The man page carries the version of project().
configure_file(${PROJECT_SOURCE_DIR}/packaging/rotlab.1.in ${PROJECT_BINARY_DIR}/packaging/rotlab.1 @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/packaging/rotlab.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# The desktop entry and its icon start rotlab-gui: only with the GUI.
if(ROTLAB_BUILD_GUI)
  install(FILES ${PROJECT_SOURCE_DIR}/packaging/rotlab.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${PROJECT_SOURCE_DIR}/packaging/rotlab.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
  # packaging/rotlab-256.png is packaging/rotlab.svg rendered by
  # `rsvg-convert -w 256 -h 256 rotlab.svg -o rotlab-256.png` (committed, so no build step needs it).
  install(FILES ${PROJECT_SOURCE_DIR}/packaging/rotlab-256.png
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/256x256/apps RENAME rotlab.png)
endif()

# ---------------------------------------------------------------------------------------------
# CPack: `cpack -G DEB` in the build folder (or `cmake --build BUILD --target package`).
set(ROTLAB_PACKAGE_MAINTAINER "rotlab maintainers <maintainers@users.noreply.rotlab.example>"
    CACHE STRING "Maintainer field of the Debian package (Name <email>)")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME rotlab)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "rotlab")
set(CPACK_PACKAGE_CONTACT "${ROTLAB_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # rotlab_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION education)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# The long description; CPack puts the summary first and formats the lines for deb-control(5).
set(CPACK_PACKAGE_DESCRIPTION "rotlab follows the lecture Rotations in Computer Graphics: basic rotations,
Euler and Tait-Bryan angles in all 24 conventions with gimbal lock, rotation
about an arbitrary axis, quaternions, rotating one vector onto another, slerp
and splines.

The rotlab command converts between every representation, composes,
interpolates and aligns rotations, and generates, solves, checks and grades
exercises. rotlab-gui is a Qt6/VTK explorer with synchronized aircraft,
gimbal, axis and sphere views, animation and export.")
# Depends: whatever dpkg-shlibdeps finds for the installed binaries (libc, libstdc++, and with
# the GUI Qt6, VTK 9.1, OpenGL, ...), from the Debian packages of the build machine.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
if(ROTLAB_BUILD_GUI)
  # Loaded at run time, so no ELF file names it: Qt's platform plugin (xcb, in libqt6gui6) is
  # found by shlibdeps through libQt6Gui; the desktop entry's icon theme needs nothing more.
  set(CPACK_DEBIAN_PACKAGE_SUGGESTS "xvfb")
endif()

# `package_source`: the tracked sources only.
set(CPACK_SOURCE_GENERATOR TGZ)
set(CPACK_SOURCE_IGNORE_FILES "/\\.git/" "/build[^/]*/" "\\.swp$")

include(CPack)
