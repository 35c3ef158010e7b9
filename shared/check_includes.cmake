cmake_policy(VERSION 3.25)
# Fails when a file of shared/${MODULE} includes a shared/ folder that is neither its own nor in
# ALLOWED (the DEPS of its library in shared/CMakeLists.txt), or any host/ or firmware/ header.
# Run as a build step: cmake -DMODULE=… -DALLOWED=… -DFILES=… -DSTAMP=… -P check_includes.cmake
set(problems "")
set(deps "${ALLOWED}")
if(NOT deps)
  set(deps "no other folder")
endif()
foreach(file ${FILES})
  file(STRINGS ${file} lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"(shared|host|firmware)/")
  foreach(line ${lines})
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([a-z]+)/([a-z_]+)/.*$" "\\1;\\2" parts
                         "${line}")
    list(GET parts 0 area)
    list(GET parts 1 folder)
    if(NOT area STREQUAL "shared")
      list(APPEND problems "${file}: ${line} (shared code includes nothing of ${area}/)")
    elseif(NOT folder STREQUAL MODULE AND NOT folder IN_LIST ALLOWED)
      list(APPEND problems
           "${file}: ${line} (shared/${MODULE} builds on ${deps}; add ${folder} to its DEPS)")
    endif()
  endforeach()
endforeach()
if(problems)
  list(JOIN problems "\n  " text)
  message(FATAL_ERROR "shared/${MODULE} includes outside its dependencies:\n  ${text}")
endif()
file(TOUCH ${STAMP})
