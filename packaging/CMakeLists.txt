# Installation (`cmake --install build --prefix DIR`) and the Debian package (`./packaging/dev package`:
# CPack's DEB generator). The desktop file, the AppStream metainfo, the icons (PNGs rendered from the
# SVG at build time), the man pages and the bash completion (generated from imulab-cli's own help).
include(GNUInstallDirs)
set(IMULAB_APP_ID org.imulab.ImuLab)
set(IMULAB_DOCDIR ${CMAKE_INSTALL_DATADIR}/doc/imulab) # the package's name, not the CMake project's
string(TIMESTAMP IMULAB_RELEASE_DATE "%Y-%m-%d" UTC)
configure_file(linux/${IMULAB_APP_ID}.metainfo.xml.in ${CMAKE_CURRENT_BINARY_DIR}/${IMULAB_APP_ID}.metainfo.xml @ONLY)

find_package(Qt6 REQUIRED COMPONENTS Gui Svg)
qt_add_executable(render_icon linux/render_icon.cpp)
target_link_libraries(render_icon PRIVATE Qt6::Gui Qt6::Svg)
set(icon_sizes 16 22 24 32 48 64 128 256)
set(icon_pngs)
foreach(s ${icon_sizes})
  list(APPEND icon_pngs ${CMAKE_CURRENT_BINARY_DIR}/icons/${s}x${s}/${IMULAB_APP_ID}.png)
endforeach()
add_custom_command(OUTPUT ${icon_pngs}
                   COMMAND render_icon ${CMAKE_CURRENT_SOURCE_DIR}/linux/${IMULAB_APP_ID}.svg ${CMAKE_CURRENT_BINARY_DIR}/icons
                           ${IMULAB_APP_ID} ${icon_sizes}
                   DEPENDS render_icon linux/${IMULAB_APP_ID}.svg COMMENT "Rendering the icon's PNGs")
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(generated_docs ${CMAKE_CURRENT_BINARY_DIR}/imulab-cli.1.gz ${CMAKE_CURRENT_BINARY_DIR}/imulab.1.gz ${CMAKE_CURRENT_BINARY_DIR}/imulab-cli)
add_custom_command(OUTPUT ${generated_docs}
                   COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/linux/make_docs.py $<TARGET_FILE:imulab-cli> ${IMULAB_VERSION}
                           ${CMAKE_CURRENT_BINARY_DIR}
                   DEPENDS imulab-cli linux/make_docs.py COMMENT "Man pages and bash completion from imulab-cli's help")
# The package's changelog (lintian wants one; a native package's is changelog.gz, without a time stamp).
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/changelog
     "imulab (${IMULAB_VERSION}) unstable; urgency=medium\n\n  * Built from the project's source by CPack.\n\n -- ${IMULAB_MAINTAINER}  ${IMULAB_CHANGELOG_DATE}\n")
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz
                   COMMAND gzip -9nf -k ${CMAKE_CURRENT_BINARY_DIR}/changelog
                   DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/changelog)
add_custom_target(imulab_desktop_files ALL DEPENDS ${icon_pngs} ${generated_docs} ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz)

install(TARGETS imulab imulab-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS imulab-report RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/imulab) # run by `imulab-cli report`
install(FILES linux/${IMULAB_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES linux/${IMULAB_APP_ID}.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${IMULAB_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES linux/${IMULAB_APP_ID}.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
foreach(s ${icon_sizes})
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/icons/${s}x${s}/${IMULAB_APP_ID}.png DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${s}x${s}/apps)
endforeach()
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/imulab-cli.1.gz ${CMAKE_CURRENT_BINARY_DIR}/imulab.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/imulab-cli DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz DESTINATION ${IMULAB_DOCDIR})
install(FILES linux/copyright DESTINATION ${IMULAB_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${IMULAB_DOCDIR}/docs)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME imulab)
set(CPACK_PACKAGE_VERSION ${IMULAB_VERSION})
set(CPACK_PACKAGE_CONTACT "${IMULAB_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "qualify MEMS IMUs for vibrating environments")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "IMU Reliability Lab runs the reliability procedure of De Pasquale and Soma\n(2010) at a test bench: six-position static test, Allan deviation,\nMIL-STD-810E vibration schedule, signal tests, before/after comparison,\nverdict and PDF report. imulab-cli does the same analyses in batch.")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://imulab.org/")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# What dpkg-shlibdeps cannot see: Qt's plugins (the SQLite driver, the platforms) are loaded at run time.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6sql6-sqlite, qt6-qpa-plugins, fonts-dejavu-core")
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
include(CPack)
