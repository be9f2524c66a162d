# The installation (issue 16 item 4): `cmake --install`, find_package(bikeofc) from a project
# of its own, and the Debian package installed, run and purged in a chroot
# (package_test.sh). Needs the whole build; the chroot part needs root and reports SKIPPED
# without it. Label: install.
add_test(NAME Install.InstallsFindsPackagesRunsAndPurgesCleanly
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(Install.InstallsFindsPackagesRunsAndPurgesCleanly PROPERTIES
                     LABELS install SKIP_RETURN_CODE 77 TIMEOUT 600 COST 600)
