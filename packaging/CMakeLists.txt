# SPDX-License-Identifier: GPL-3.0-or-later
# Installation of the data files and the Debian package. In a build directory:
#   cpack -G DEB        ->  furrow_<version>_<arch>.deb
# The package depends on the system's Qt 6, PROJ and the C++ runtime (found by dpkg-shlibdeps
# from the executables) plus the data and plugin packages the linker cannot see.

set(FURROW_EXAMPLES_DIR ${PROJECT_SOURCE_DIR}/resources/examples)
if(EXISTS ${FURROW_EXAMPLES_DIR})
    install(DIRECTORY ${FURROW_EXAMPLES_DIR}/
            DESTINATION ${CMAKE_INSTALL_DATADIR}/furrow/examples
            FILES_MATCHING PATTERN "*.furrow" PATTERN "*.csv" PATTERN "*.geojson")
endif()
# Debian looks for the licence in /usr/share/doc/<package>/copyright.
install(FILES copyright DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/furrow)

if(FURROW_BUILD_GUI)
    install(FILES furrow.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
    install(FILES furrow-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages RENAME furrow.xml)
    install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/furrow.svg
            DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
endif()

set(FURROW_PACKAGE_MAINTAINER "Furrow developers <furrow@example.org>"
    CACHE STRING "Maintainer written into the Debian package")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME furrow)
set(CPACK_PACKAGE_VENDOR "The Furrow developers")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "tillage path planner for tractors")
set(CPACK_PACKAGE_DESCRIPTION
"Furrow plans the path of a tractor tilling a convex field: the headland, every
working pass and every turn, with the length and time of the path. It follows
Shieh (1993) for continuous and return plowing with a mounted implement, and
Trendafilov (2018) for the headland turns of trailed implements.

The package holds the desktop application (furrow), the command-line tool
(furrow-cli) and an example project.")
set(CPACK_PACKAGE_CONTACT "${FURROW_PACKAGE_MAINTAINER}")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${FURROW_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${PROJECT_HOMEPAGE_URL}")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Not seen by dpkg-shlibdeps: PROJ's grids and database (proj-data), and the SVG icon engine
# plugin that draws the bundled icons (libqt6svg6).
set(CPACK_DEBIAN_PACKAGE_DEPENDS "proj-data")
if(FURROW_BUILD_GUI)
    string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", libqt6svg6")
    # Qt's own dialogs and buttons in the user's language; a font with the Traditional
    # Chinese characters (without one, that translation shows as empty boxes).
    set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-translations-l10n, fonts-noto-cjk")
endif()
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)

include(CPack)
