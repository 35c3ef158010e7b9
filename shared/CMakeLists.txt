# Code both the host and the firmware compile: no exceptions, no RTTI, no heap after setup.
# One library per folder, each naming the folders it builds on; a `#include "shared/<folder>/…"`
# of a folder that is not among them fails the build (check_includes.cmake).
#
#   core     status, fixed containers, capacities, CRC-32
#   logic    proposition sets and guards
#   planner  graphs, Dijkstra, lassos, detours, horizons
#   image    the model image format and its reader
#   model    the agent's view of a model, the union model
#   wire     frames, messages, handshake, sessions
#   deploy   the deployment record

set(COUPLET_SHARED_MODULES "")
set(COUPLET_SHARED_STAMPS "")

# couplet_shared_module(<folder> [DEPS <folder>...] [LIBS <library>...])
function(couplet_shared_module name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "DEPS;LIBS")
  set(target couplet_shared_${name})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  file(GLOB headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.h)
  if(sources)
    add_library(${target} STATIC ${sources})
    set(scope PUBLIC)
    couplet_firmware_rules(${target})
  else()
    add_library(${target} INTERFACE)
    set(scope INTERFACE)
  endif()
  # Built against the tree; installed, the headers keep their paths under include/couplet/.
  target_include_directories(${target} ${scope} $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                             $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/couplet>)
  set_target_properties(${target} PROPERTIES EXPORT_NAME shared_${name})
  foreach(dep ${arg_DEPS})
    target_link_libraries(${target} ${scope} couplet_shared_${dep})
  endforeach()
  if(arg_LIBS)
    target_link_libraries(${target} ${scope} ${arg_LIBS})
  endif()

  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/${name}.includes-checked)
  add_custom_command(
    OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -DMODULE=${name} "-DALLOWED=${arg_DEPS}"
            "-DFILES=${sources};${headers}" -DSTAMP=${stamp}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake
    DEPENDS ${sources} ${headers} ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake
    COMMENT "Checking the includes of shared/${name}"
    VERBATIM)
  set(COUPLET_SHARED_MODULES ${COUPLET_SHARED_MODULES} ${target} PARENT_SCOPE)
  set(COUPLET_SHARED_STAMPS ${COUPLET_SHARED_STAMPS} ${stamp} PARENT_SCOPE)
endfunction()

couplet_shared_module(core)
couplet_shared_module(logic)
couplet_shared_module(planner DEPS core)
couplet_shared_module(image DEPS core logic planner)
couplet_shared_module(model DEPS core logic planner image)
couplet_shared_module(wire DEPS core logic LIBS PkgConfig::SODIUM)
couplet_shared_module(deploy DEPS core logic)

# Every build passes through core, so the include check runs before anything compiles.
add_custom_target(couplet_shared_includes DEPENDS ${COUPLET_SHARED_STAMPS})
add_dependencies(couplet_shared_core couplet_shared_includes)

# All of shared/, for the host and the firmware.
add_library(couplet_shared INTERFACE)
target_link_libraries(couplet_shared INTERFACE ${COUPLET_SHARED_MODULES})
# Code that links the firmware and the host in one program must name Asio's services alike
# (the top CMakeLists.txt says why, and defines it for the tree); consumers of the installed
# libraries get the same, and C++20.
target_compile_definitions(couplet_shared INTERFACE $<INSTALL_INTERFACE:BOOST_ASIO_NO_TYPEID>)
target_compile_features(couplet_shared INTERFACE cxx_std_20)
set_target_properties(couplet_shared PROPERTIES EXPORT_NAME shared)
