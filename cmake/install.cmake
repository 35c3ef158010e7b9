# `cmake --install`: the two programs, the libraries of shared/, the host and the firmware with
# their headers and a CMake package (find_package(couplet) gives couplet::host,
# couplet::firmware, couplet::shared and one couplet::shared_<folder> per folder of shared/),
# the scenarios and their JSON Schema, and man pages made from the programs' --help.
# docs/install.md says what lands where.
#
# `couplet run` looks for couplet-agent next to its own executable (host/deploy/agents.cpp), so
# both go to the same bin/ directory.
include(CMakePackageConfigHelpers)

set(COUPLET_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/couplet)
set(COUPLET_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/couplet)
set(COUPLET_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/couplet)

install(TARGETS couplet couplet-agent RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The libraries, under the names the package exports.
set_target_properties(couplet_host PROPERTIES EXPORT_NAME host)
set_target_properties(couplet_firmware PROPERTIES EXPORT_NAME firmware)
get_target_property(couplet_shared_modules couplet_shared INTERFACE_LINK_LIBRARIES)
install(TARGETS couplet_host couplet_firmware couplet_shared ${couplet_shared_modules}
        EXPORT coupletTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${COUPLET_INSTALL_INCLUDEDIR})
# host/cli/ and firmware/app/ belong to the programs, not to the libraries.
foreach(dir shared host firmware)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${COUPLET_INSTALL_INCLUDEDIR}/${dir}
          FILES_MATCHING PATTERN "*.h" PATTERN "cli" EXCLUDE PATTERN "app" EXCLUDE)
endforeach()
install(FILES ${CMAKE_BINARY_DIR}/generated/couplet/version.h
        DESTINATION ${COUPLET_INSTALL_INCLUDEDIR}/couplet)

install(EXPORT coupletTargets NAMESPACE couplet:: DESTINATION ${COUPLET_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/coupletConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/cmake/coupletConfig.cmake
                              INSTALL_DESTINATION ${COUPLET_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/coupletConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cmake/coupletConfig.cmake
              ${CMAKE_BINARY_DIR}/cmake/coupletConfigVersion.cmake
        DESTINATION ${COUPLET_INSTALL_CMAKEDIR})

# The scenarios, their maps and benchmark inputs, and configs/schema.json.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs DESTINATION ${COUPLET_INSTALL_DATADIR})

# Man pages from --help (help2man): couplet(1), couplet-agent(1) and couplet-COMMAND(1) for
# every command in host/cli/cmd_*.cpp. Built with the default target, not with `couplet` alone;
# not in sanitized builds, whose programs are for the tests.
find_program(COUPLET_HELP2MAN help2man)
if(COUPLET_SANITIZE OR COUPLET_SANITIZE_THREAD)
  message(STATUS "Sanitized build: no man pages")
elseif(COUPLET_HELP2MAN)
  set(man_dir ${CMAKE_BINARY_DIR}/man)
  set(man_pages "")
  # couplet_man_page(<page> <program> <one-line description> [<command>])
  function(couplet_man_page page program description)
    set(command "")
    if(ARGC GREATER 3)
      set(command -DCOMMAND=${ARGV3})
    endif()
    add_custom_command(
      OUTPUT ${man_dir}/${page}.1.gz
      COMMAND ${CMAKE_COMMAND} -DHELP2MAN=${COUPLET_HELP2MAN} -DPROGRAM=$<TARGET_FILE:${program}>
              -DPAGE=${page} -DNAME=${description} -DVERSION=${PROJECT_VERSION} ${command}
              -DOUT=${man_dir}/${page}.1.gz -P ${CMAKE_CURRENT_LIST_DIR}/man_page.cmake
      DEPENDS ${program} ${CMAKE_CURRENT_LIST_DIR}/man_page.cmake
      COMMENT "Writing the man page ${page}(1)"
      VERBATIM)
    set(man_pages ${man_pages} ${man_dir}/${page}.1.gz PARENT_SCOPE)
  endfunction()
  couplet_man_page(couplet couplet "plan, deploy, run and verify coupled LTL missions")
  couplet_man_page(couplet-agent couplet-agent "the couplet agent runtime, one process per robot")
  file(GLOB command_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/host/cli/cmd_*.cpp)
  foreach(src ${command_sources})
    get_filename_component(command ${src} NAME_WE)
    string(REGEX REPLACE "^cmd_" "" command ${command})
    # The page's one-line description is the command's own summary, as `couplet --help` lists it.
    file(READ ${src} text)
    set(summary "couplet ${command}")
    if(text MATCHES "register_command\\([ \t\r\n]*{\"${command}\",[ \t\r\n]*\"([^\"]*)\"")
      set(summary "${CMAKE_MATCH_1}")
    endif()
    couplet_man_page(couplet-${command} couplet "${summary}" ${command})
  endforeach()
  add_custom_target(couplet_man ALL DEPENDS ${man_pages})
  install(FILES ${man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "help2man not found: no man pages (scripts/setup.sh installs it)")
endif()

# The Python module (python/, when present) has its install rules in python/CMakeLists.txt;
# they join this install and the Debian package (cmake/package.cmake) as they are.
