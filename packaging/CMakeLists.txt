# packaging/: what `cmake --install` puts on a system and the Debian package CPack makes of it (issue 8):
# the two binaries, desktop entry, icons, AppStream metainfo, MIME types, man pages and the user guide.
# `cpack -G DEB` in the build folder writes cropcloud_<version>_<arch>.deb; its Depends come from dpkg-shlibdeps.
include(GNUInstallDirs)

# The binaries link our own libraries statically and Debian's from the default search path, so neither the build
# tree nor the installed files need an RPATH; an empty install RPATH keeps the packaged binaries free of one.
set_target_properties(cropcloud-cli PROPERTIES INSTALL_RPATH "")
install(TARGETS cropcloud-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET cropcloud)
  set_target_properties(cropcloud PROPERTIES INSTALL_RPATH "")
  install(TARGETS cropcloud RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

set(PKG_OUT ${CMAKE_CURRENT_BINARY_DIR})
set(PKG_GENERATED)

# Man page of the CLI from its own --help, so subcommands added later are listed without editing anything here.
add_custom_command(
  OUTPUT ${PKG_OUT}/cropcloud-cli.1
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/make_manpage.sh $<TARGET_FILE:cropcloud-cli> ${PKG_OUT}/cropcloud-cli.1
          ${PROJECT_VERSION}
  DEPENDS cropcloud-cli ${CMAKE_CURRENT_SOURCE_DIR}/make_manpage.sh
  COMMENT "Writing the cropcloud-cli(1) man page from cropcloud-cli --help"
  VERBATIM)
# Debian installs man pages compressed (gzip -9n: no name or time stamp, so the package is reproducible).
foreach(page cropcloud-cli.1 cropcloud.1)
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/${page})
  if(page STREQUAL cropcloud-cli.1)
    set(src ${PKG_OUT}/${page})
  endif()
  add_custom_command(OUTPUT ${PKG_OUT}/${page}.gz COMMAND sh -c "gzip -9n < '${src}' > '${PKG_OUT}/${page}.gz'"
                     DEPENDS ${src} VERBATIM)
  list(APPEND PKG_GENERATED ${PKG_OUT}/${page}.gz)
endforeach()

configure_file(org.cropcloud.cropcloud.metainfo.xml ${PKG_OUT}/org.cropcloud.cropcloud.metainfo.xml @ONLY)
# Debian wants a native package's changelog as usr/share/doc/<package>/changelog.gz.
configure_file(changelog.in ${PKG_OUT}/changelog @ONLY)
add_custom_command(OUTPUT ${PKG_OUT}/changelog.gz
                   COMMAND sh -c "gzip -9n < '${PKG_OUT}/changelog' > '${PKG_OUT}/changelog.gz'"
                   DEPENDS ${PKG_OUT}/changelog VERBATIM)
list(APPEND PKG_GENERATED ${PKG_OUT}/changelog.gz)

# PNG icons rendered from the SVG; without rsvg-convert the scalable icon alone still satisfies the icon theme.
find_program(RSVG_CONVERT rsvg-convert)
set(PKG_ICON_SIZES 16 24 32 48 64 128 256)
if(RSVG_CONVERT)
  foreach(size ${PKG_ICON_SIZES})
    set(png ${PKG_OUT}/icons/${size}x${size}/cropcloud.png)
    add_custom_command(
      OUTPUT ${png}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${PKG_OUT}/icons/${size}x${size}
      COMMAND ${RSVG_CONVERT} -w ${size} -h ${size} ${CMAKE_CURRENT_SOURCE_DIR}/icons/cropcloud.svg -o ${png}
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/icons/cropcloud.svg
      VERBATIM)
    list(APPEND PKG_GENERATED ${png})
    install(FILES ${png} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
  endforeach()
else()
  message(STATUS "rsvg-convert not found (librsvg2-bin): installing the SVG icon only")
endif()

# The user guide as HTML for Help > User guide; the Markdown pages are installed next to it either way.
# The guide's pages and pictures are content, not sources: globbed, so a new page needs no edit here.
file(GLOB PKG_DOC_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/docs/*.md ${CMAKE_SOURCE_DIR}/docs/screenshots/*.png)
find_program(CMARK_GFM cmark-gfm)
if(CMARK_GFM AND PKG_DOC_SOURCES)
  add_custom_command(
    OUTPUT ${PKG_OUT}/doc-html/index.html
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${PKG_OUT}/doc-html
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/make_docs_html.sh ${CMARK_GFM} ${CMAKE_SOURCE_DIR}/docs ${PKG_OUT}/doc-html
    DEPENDS ${PKG_DOC_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/make_docs_html.sh
    COMMENT "Writing the user guide as HTML"
    VERBATIM)
  list(APPEND PKG_GENERATED ${PKG_OUT}/doc-html/index.html)
  install(DIRECTORY ${PKG_OUT}/doc-html/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
else()
  message(STATUS "cmark-gfm not found: the user guide is installed as Markdown only")
endif()
add_custom_target(packaging_files ALL DEPENDS ${PKG_GENERATED})

install(FILES org.cropcloud.cropcloud.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${PKG_OUT}/org.cropcloud.cropcloud.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES cropcloud.mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages RENAME cropcloud.xml)
install(FILES icons/cropcloud.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${PKG_OUT}/cropcloud.1.gz ${PKG_OUT}/cropcloud-cli.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} FILES_MATCHING PATTERN "*.md" PATTERN "*.png")
install(FILES copyright ${PKG_OUT}/changelog.gz DESTINATION ${CMAKE_INSTALL_DOCDIR})

# ---- CPack: the Debian package ---------------------------------------------------------------------------------
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME cropcloud)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "cropcloud developers")
set(CPACK_PACKAGE_CONTACT "cropcloud developers <dev@cropcloud.local>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "LiDAR maps of fields: plots, trees and plants for agronomists")
set(CPACK_PACKAGE_DESCRIPTION
    "cropcloud opens assembled LiDAR maps of fields (LAS, LAZ, PCD, PLY, XYZ),
fits the ground, detects and edits plot grids, marks orchard trees, clusters
single plants and measures percentile heights, crown widths and spacings.
cropcloud-cli runs the same analysis headless for batch work.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Runtime libraries only: dpkg-shlibdeps maps every shared library the binaries load to the package shipping it.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Software OpenGL for VTK when the machine has no other driver (a headless server, a virtual machine).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libgl1-mesa-dri")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "xvfb")
include(CPack)
configure_file(cpack_prebuilt.cmake.in ${PKG_OUT}/cpack_prebuilt.cmake @ONLY)

if(CROPCLOUD_BUILD_TESTS)
  # Builds the .deb from the binaries already built, unpacks it with dpkg -x and runs what it installed.
  add_test(NAME package_deb
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_package.sh ${CMAKE_BINARY_DIR} ${PKG_OUT}/test-package
                   ${CMAKE_COMMAND} ${CMAKE_CPACK_COMMAND})
  set_tests_properties(package_deb PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS packaging)
endif()
