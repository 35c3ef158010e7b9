# `cpack -G DEB` in the build folder: one Debian package `couplet` holding everything
# cmake/install.cmake installs, under /usr. Its Depends are what dpkg-shlibdeps finds the two
# programs linked against (libc6, libstdc++6, libgcc-s1, libsodium23,
# libboost-program-options1.74.0) when dpkg-dev is installed, else that list as written here.
set(COUPLET_PACKAGE_MAINTAINER "couplet maintainers <couplet@localhost>"
    CACHE STRING "Maintainer field of the Debian package")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME couplet)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR couplet)
set(CPACK_PACKAGE_CONTACT ${COUPLET_PACKAGE_MAINTAINER})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "plan, deploy, run and verify robot teams with coupled LTL tasks")
set(CPACK_PACKAGE_DESCRIPTION
    "couplet plans and runs teams of robots whose tasks are written in linear temporal logic and \
coupled. The host tool `couplet` translates the tasks, builds the products, deploys one \
`couplet-agent` process per robot, runs the mission in lockstep over authenticated TCP, \
verifies the recorded trace and writes an HTML report. The package also holds the static \
libraries and headers with a CMake package (find_package(couplet)), the example scenarios \
and their JSON Schema (/usr/share/couplet/configs) and man pages.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Building against the libraries needs these (find_package(couplet) looks for them).
set(CPACK_DEBIAN_PACKAGE_SUGGESTS
    "cmake, pkg-config, libboost-dev, libeigen3-dev, nlohmann-json3-dev, libsodium-dev")
find_program(COUPLET_DPKG_SHLIBDEPS dpkg-shlibdeps)
if(COUPLET_DPKG_SHLIBDEPS)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
else()
  set(CPACK_DEBIAN_PACKAGE_DEPENDS
      "libc6, libstdc++6, libgcc-s1, libsodium23, libboost-program-options1.74.0")
endif()
include(CPack)
