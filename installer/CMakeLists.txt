# Debian packages: dynalabel-cli (the headless tool) and dynalabel (the GUI, with desktop entry).
install(FILES dynalabel.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications COMPONENT gui)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/dynalabel.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps COMPONENT gui)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME dynalabel)
set(CPACK_PACKAGE_VENDOR "dynalabel developers")
set(CPACK_PACKAGE_CONTACT "dynalabel developers <dynalabel@localhost>")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_CLI_PACKAGE_NAME dynalabel-cli)
set(CPACK_DEBIAN_GUI_PACKAGE_NAME dynalabel)
# Qt's own German strings (dialog buttons) come from the system's Qt translations.
set(CPACK_DEBIAN_GUI_PACKAGE_RECOMMENDS "qt6-translations-l10n")
set(CPACK_DEBIAN_GUI_PACKAGE_DEPENDS "dynalabel-cli (= ${PROJECT_VERSION})")
set(CPACK_COMPONENT_CLI_DESCRIPTION "dynalabel command-line tool: simulate, label, evaluate, export")
set(CPACK_COMPONENT_GUI_DESCRIPTION "dynalabel review and correction GUI")
set(CPACK_COMPONENTS_ALL cli gui)
include(CPack)
