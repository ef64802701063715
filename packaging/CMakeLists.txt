# The Debian package (`cpack -G DEB` in the build folder, or tools/package.sh): one package
# `ommgps` holding the CLI, the QGIS plugin module, the Python package that is both the QGIS
# shim and the module `import ommgps` finds, the output styles, the demo's sample data, a
# man page and the Debian copyright and changelog files.
include(GNUInstallDirs)

# The Python package is installed once, in QGIS's plugin folder (where QGIS and
# qgis_process look without any setting); Debian's python3 reaches the same folder through a
# relative symlink, so `import ommgps` is one package wherever it is found.
set(OMMGPS_PYTHON_LINK ${CMAKE_CURRENT_BINARY_DIR}/dist-packages/ommgps)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/dist-packages)
file(CREATE_LINK ../../../share/qgis/python/plugins/ommgps ${OMMGPS_PYTHON_LINK} SYMBOLIC)
install(FILES ${OMMGPS_PYTHON_LINK} DESTINATION lib/python3/dist-packages)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/ui/styles/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ommgps/styles)

set(doc_dir ${CMAKE_INSTALL_DATADIR}/doc/ommgps)
install(FILES debian/copyright DESTINATION ${doc_dir})
install(FILES debian/lintian-overrides DESTINATION ${CMAKE_INSTALL_DATADIR}/lintian/overrides
        RENAME ommgps)
# A native package's changelog is changelog.gz, compressed to the maximum (Debian policy 12.7).
set(changelog_gz ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz)
add_custom_command(OUTPUT ${changelog_gz}
                   COMMAND gzip -9nc ${CMAKE_CURRENT_SOURCE_DIR}/debian/changelog > ${changelog_gz}
                   DEPENDS debian/changelog VERBATIM)
set(package_docs ${changelog_gz})

# The man page, from `ommgps --help` (help2man), where help2man is installed.
find_program(HELP2MAN help2man)
if(HELP2MAN)
  set(man_gz ${CMAKE_CURRENT_BINARY_DIR}/ommgps.1.gz)
  add_custom_command(
    OUTPUT ${man_gz}
    COMMAND ${HELP2MAN} --no-info --no-discard-stderr --section=1
            --version-string=${PROJECT_VERSION} --name=${PROJECT_DESCRIPTION}
            --output=${CMAKE_CURRENT_BINARY_DIR}/ommgps.1 $<TARGET_FILE:ommgps_cli>
    COMMAND gzip -9nf ${CMAKE_CURRENT_BINARY_DIR}/ommgps.1
    DEPENDS ommgps_cli VERBATIM)
  install(FILES ${man_gz} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  list(APPEND package_docs ${man_gz})
else()
  message(STATUS "help2man not found: the package will have no man page")
endif()
add_custom_target(ommgps_package_docs ALL DEPENDS ${package_docs})
install(FILES ${changelog_gz} DESTINATION ${doc_dir})

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME ommgps)
set(CPACK_PACKAGE_VENDOR "OMMGPS project")
set(CPACK_PACKAGE_CONTACT "OMMGPS project <ommgps@example.invalid>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
# The extended description: lines under 80 characters (Debian policy 5.6.13).
set(CPACK_PACKAGE_DESCRIPTION
    "OMMGPS positions a vehicle on a known route (a bus route, a railway) every\n\
second from GPS and its odometer, and tells how accurate each GPS fix really\n\
is, after Taylor et al. (2006). This package holds the ommgps command-line\n\
tool, the native QGIS plugin (with its Processing provider for QGIS and\n\
qgis_process) and the Python module ommgps.")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# shlibdeps finds the libraries the binaries link; the Python module needs these besides.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3, python3-numpy, python3-pandas")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qgis, python3-qgis, python3-geopandas")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "python3-dask, python3-distributed")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)
