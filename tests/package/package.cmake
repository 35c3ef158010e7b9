# The Debian package built, unpacked and used from the unpacked tree (label `package`;
# tests/package/package_test.sh). Not in sanitized builds: a consumer linking their libraries
# would need the sanitizer flags too, and the package is the Release one. About 20 s of CPU time
# (cpack runs `file` on every installed file for dpkg-shlibdeps); the timeout leaves room for a
# busy machine.
if(NOT COUPLET_SANITIZE AND NOT COUPLET_SANITIZE_THREAD)
  add_test(NAME package_deb COMMAND ${CMAKE_CURRENT_LIST_DIR}/package_test.sh ${PROJECT_BINARY_DIR}
           ${PROJECT_VERSION})
  set_tests_properties(package_deb PROPERTIES LABELS package TIMEOUT 900 SKIP_RETURN_CODE 77)
endif()
