# `cmake --install` and `cpack -G DEB` (README "Install"). GNUInstallDirs layout:
#   bin/                              suiboku, suiboku-cli, dobot-sim
#   share/suiboku/models/             the shipped meshes and the simplifier (core/io/data_files)
#   share/suiboku/resources/          the default calibration
#   share/suiboku/icons/              the tool bar's fallback icons (also compiled in)
#   share/doc/suiboku/                README and docs/
#   share/applications/               suiboku.desktop
#   share/icons/hicolor/scalable/apps suiboku.svg
#   share/mime/packages/              suiboku.xml (*.suiboku: application/x-suiboku-project;
#                                     the PLY and OFF mesh types bookworm does not define)
#   share/man/man1/                   suiboku.1.gz, suiboku-cli.1.gz, dobot-sim.1.gz
#   share/doc/suiboku/                copyright, changelog.gz (resources/debian/)
# The headless build (SUIBOKU_BUILD_GUI OFF) installs the two headless programs, their data and
# man pages; the desktop application, its icons and its desktop integration need the GUI.
set(suiboku_programs suiboku-cli dobot-sim)
if(SUIBOKU_BUILD_GUI)
  list(PREPEND suiboku_programs suiboku)
endif()
install(TARGETS ${suiboku_programs} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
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
# docs/README.md links the model notes as ../models/: they stand beside docs/ there too.
install(FILES models/README.md models/simplifier.md models/simplifier_bunny.png
  models/simplifier_curve.png models/simplifier_examples.png
  DESTINATION ${SUIBOKU_INSTALL_DOCDIR}/models)
if(SUIBOKU_BUILD_GUI)
  install(FILES resources/desktop/suiboku.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES resources/desktop/suiboku.svg
    DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
  install(FILES resources/desktop/suiboku-mime.xml
    DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages RENAME suiboku.xml)
endif()

# The man pages are each program's --help and --version, turned into roff by help2man, so the
# usage is written once; gzipped (-n: no timestamp, reproducible) as Debian installs them.
find_program(SUIBOKU_HELP2MAN help2man REQUIRED)
find_program(SUIBOKU_GZIP gzip REQUIRED)
set(suiboku_man_suiboku "desktop application: edit the brush strokes of a 3D model's ink painting")
set(suiboku_man_suiboku-cli "turn a 3D model into an ink painting and a robot program, headless")
set(suiboku_man_dobot-sim "a simulated Dobot Magician robot arm on a pseudo-terminal")
set(suiboku_man_pages)
set(suiboku_man_help_suiboku --help)
set(suiboku_man_help_suiboku-cli --help-all)  # every command's options, not only the synopses
set(suiboku_man_help_dobot-sim --help)
foreach(program ${suiboku_programs})
  set(page ${CMAKE_BINARY_DIR}/man/${program}.1)
  add_custom_command(OUTPUT ${page}.gz
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/man
    COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY
      --unset=QT_QPA_PLATFORM ${SUIBOKU_HELP2MAN} --no-info --name=${suiboku_man_${program}}
      --help-option=${suiboku_man_help_${program}}
      --output=${page} $<TARGET_FILE:${program}>
    COMMAND ${SUIBOKU_GZIP} -9nf ${page}
    DEPENDS ${program} VERBATIM
    COMMENT "Man page of ${program} from its --help")
  list(APPEND suiboku_man_pages ${page}.gz)
endforeach()
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/debian/changelog.gz
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/debian
  COMMAND ${SUIBOKU_GZIP} -9nc ${PROJECT_SOURCE_DIR}/resources/debian/changelog
    > ${CMAKE_BINARY_DIR}/debian/changelog.gz
  DEPENDS ${PROJECT_SOURCE_DIR}/resources/debian/changelog VERBATIM)
add_custom_target(suiboku_man_pages ALL
  DEPENDS ${suiboku_man_pages} ${CMAKE_BINARY_DIR}/debian/changelog.gz)
install(FILES ${suiboku_man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES resources/debian/copyright ${CMAKE_BINARY_DIR}/debian/changelog.gz
  DESTINATION ${SUIBOKU_INSTALL_DOCDIR})

# The Debian package: installed under /usr; its dependencies are the shared libraries the
# executables link (dpkg-shlibdeps). shared-mime-info, desktop-file-utils and hicolor-icon-theme
# refresh their caches through dpkg triggers, so the package needs no maintainer scripts.
set(CPACK_PACKAGE_NAME suiboku)
set(CPACK_PACKAGE_VENDOR "Suiboku")
set(CPACK_PACKAGE_CONTACT "Suiboku maintainers <maintainers@users.noreply.example>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "Turns a 3D model into an oriental ink painting drawn by a Dobot Magician")
# Debian's extended description: lines of at most 80 characters (lintian), one per line here.
string(JOIN "\n" CPACK_PACKAGE_DESCRIPTION
  "Suiboku extracts the lines of a mesh, simplifies and vectorizes them into"
  "brush strokes that the artist edits in a desktop application, renders the"
  "ink painting, and plans and draws it on a Dobot Magician robot arm or on"
  "the simulated one, dobot-sim.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The tool bar's SVG icons are drawn by Qt's SVG plugins, which no executable links.
if(SUIBOKU_BUILD_GUI)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6svg6")
endif()
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "shared-mime-info, desktop-file-utils, hicolor-icon-theme")
set(CPACK_STRIP_FILES ON)
set(CPACK_GENERATOR DEB)
include(CPack)
