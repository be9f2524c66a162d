# What `cmake --install` puts where, and the Debian package of the same tree (`cpack -G DEB`
# in the build directory): docs/INSTALL.md lists the layout. The binaries, man page and
# completions are installed by their own directories (cli/, coordinator/, worker/,
# protocol/); this file adds the core for find_package(bikeofc), the schema, the examples,
# the systemd units at the prefix's own paths, and the package's metadata.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The core library and headers, and the CMake package config naming them bikeofc::core.
install(TARGETS bikeofc_core bikeofc_core_values EXPORT bikeofcTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/include/bikeofc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(BIKEOFC_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/bikeofc)
install(EXPORT bikeofcTargets NAMESPACE bikeofc:: DESTINATION ${BIKEOFC_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/bikeofcConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/bikeofcConfig.cmake
                              INSTALL_DESTINATION ${BIKEOFC_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/bikeofcConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/bikeofcConfig.cmake ${PROJECT_BINARY_DIR}/bikeofcConfigVersion.cmake
        DESTINATION ${BIKEOFC_CMAKE_DIR})

# The experiment schema and the shipped specs, for editors and for `bikeofc run`.
install(FILES ${PROJECT_SOURCE_DIR}/schemas/experiment.schema.json
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bikeofc/schema)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/schemas/examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/bikeofc/examples)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)
# The documents that --help, the man pages and error messages cite ("docs/MODEL.md section
# 6"), under share/doc/bikeofc/ with the same names (docs/X.md as docs/X.md, so a citation
# reads the same installed), the figures they show, and the licence, citation and changelog
# (Debian's copyright file by its name).
file(GLOB BIKEOFC_CITED_DOCS ${PROJECT_SOURCE_DIR}/docs/*.md)
install(FILES ${BIKEOFC_CITED_DOCS} DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/figures/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs/figures
        FILES_MATCHING PATTERN "*.png")
install(FILES ${PROJECT_SOURCE_DIR}/deploy/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR}/deploy)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/CHANGELOG.md
              ${PROJECT_SOURCE_DIR}/CITATION.cff ${PROJECT_SOURCE_DIR}/deploy/debian/copyright
        DESTINATION ${CMAKE_INSTALL_DOCDIR})

# The systemd units where systemd finds a package's units, naming the launcher of the prefix
# they are installed to (deploy/systemd/ names /usr/local, where deploy/install-host puts
# it). Rewritten at install time: `cmake --install --prefix` and CPack (/usr) choose it then.
foreach(unit bikeofc-coordinator@.service bikeofc-worker@.service)
  install(CODE "
    file(READ \"${PROJECT_SOURCE_DIR}/deploy/systemd/${unit}\" text)
    string(REPLACE \"/usr/local/\" \"\${CMAKE_INSTALL_PREFIX}/\" text \"\${text}\")
    file(WRITE \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/lib/systemd/system/${unit}\" \"\${text}\")
    message(STATUS \"Installing: \$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/lib/systemd/system/${unit}\")")
endforeach()

# The Debian package: what the install above lays out under /usr, with the service account
# made on install and removed on purge (deploy/debian/), and its library dependencies
# computed by dpkg-shlibdeps.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME bikeofc)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Monte-Carlo experiments on models of human bicycle balance control")
set(CPACK_PACKAGE_CONTACT "bikeofc developers <dev@bikeofc.invalid>")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The Python package (python/) is built for Debian's python3 of this build (its ABI) and
# imports numpy and pandas.
if(BIKEOFC_PYTHON_VERSION)
  string(REPLACE "." ";" _bikeofc_python_version "${BIKEOFC_PYTHON_VERSION}")
  list(GET _bikeofc_python_version 0 _bikeofc_python_major)
  list(GET _bikeofc_python_version 1 _bikeofc_python_minor)
  math(EXPR _bikeofc_python_next "${_bikeofc_python_minor} + 1")
  set(CPACK_DEBIAN_PACKAGE_DEPENDS
      "passwd, python3 (>= ${BIKEOFC_PYTHON_VERSION}), python3 (<< ${_bikeofc_python_major}.${_bikeofc_python_next}), python3-numpy, python3-pandas")
else()  # no Python package in this build
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "passwd")
endif()
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "gnuplot-nox, sqlite3")
# What a project that links bikeofc::core (find_package(bikeofc)) needs besides.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "cmake, g++, libeigen3-dev, libxsimd-dev")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${PROJECT_SOURCE_DIR}/deploy/debian/postinst
                                       ${PROJECT_SOURCE_DIR}/deploy/debian/prerm
                                       ${PROJECT_SOURCE_DIR}/deploy/debian/postrm)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_STRIP_FILES ON)
include(CPack)
