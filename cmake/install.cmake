# `cmake --install` and `cpack -G DEB` (README "Install"). GNUInstallDirs layout:
#   bin/                              suiboku, suiboku-cli, dobot-sim
#   share/suiboku/models/             the shipped meshes and the simplifier (core/io/data_files)
#   share/suiboku/resources/          the default calibration
#   share/suiboku/icons/              the tool bar's fallback icons (also compiled in)
#   share/doc/suiboku/                README and docs/
#   share/applications/               suiboku.desktop
#   share/icons/hicolor/scalable/apps suiboku.svg
#   share/mime/packages/              suiboku.xml (*.suiboku: application/x-suiboku-project)
install(TARGETS suiboku suiboku-cli dobot-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES
  models/bunny.ply models/elephant.ply models/teapot.ply
  models/simplifier.onnx models/simplifier.json models/simplifier.md models/README.md
  DESTINATION ${SUIBOKU_INSTALL_DATADIR}/models)
install(FILES resources/calibration.json resources/README.md
  DESTINATION ${SUIBOKU_INSTALL_DATADIR}/resources)
install(DIRECTORY resources/icons/ DESTINATION ${SUIBOKU_INSTALL_DATADIR}/icons
  FILES_MATCHING PATTERN "*.svg")
install(FILES README.md DESTINATION ${SUIBOKU_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${SUIBOKU_INSTALL_DOCDIR}/docs)
install(FILES resources/desktop/suiboku.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES resources/desktop/suiboku.svg
  DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES resources/desktop/suiboku-mime.xml
  DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages RENAME suiboku.xml)

# The Debian package: installed under /usr; its dependencies are the shared libraries the
# executables link (dpkg-shlibdeps). shared-mime-info, desktop-file-utils and hicolor-icon-theme
# refresh their caches through dpkg triggers, so the package needs no maintainer scripts.
set(CPACK_PACKAGE_NAME suiboku)
set(CPACK_PACKAGE_VENDOR "Suiboku")
set(CPACK_PACKAGE_CONTACT "Suiboku maintainers <maintainers@users.noreply.example>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "Turns a 3D model into an oriental ink painting drawn by a Dobot Magician")
set(CPACK_PACKAGE_DESCRIPTION
  "Suiboku extracts the lines of a mesh, simplifies and vectorizes them into brush strokes that \
the artist edits in a desktop application, renders the ink painting and plans and draws it on a \
Dobot Magician robot arm (or the simulated one, dobot-sim).")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The tool bar's SVG icons are drawn by Qt's SVG plugins, which no executable links.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6svg6")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "shared-mime-info, desktop-file-utils, hicolor-icon-theme")
set(CPACK_STRIP_FILES ON)
set(CPACK_GENERATOR DEB)
include(CPack)
