# One doctest executable per test folder (tests/<area>/<module>/), registered with CTest.
# Folders mirror the source tree, so a module's tests are one step away from its code.
add_library(couplet_doctest_main OBJECT doctest_main.cpp)
target_link_libraries(couplet_doctest_main PUBLIC doctest::doctest)

file(GLOB_RECURSE COUPLET_TEST_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
set(COUPLET_TEST_DIRS "")
foreach(f ${COUPLET_TEST_FILES})
  get_filename_component(d ${f} DIRECTORY)
  list(APPEND COUPLET_TEST_DIRS ${d})
endforeach()
list(REMOVE_DUPLICATES COUPLET_TEST_DIRS)

# Folders whose files share helper names in their anonymous namespaces (each file its own
# data_dir(), load_text(), error_of(); its own graph capacities kV, kE and static storage):
# compiled one file at a time even with COUPLET_UNITY. Also host/run/unit, where GCC 12 at -O3
# reports a -Wrestrict false positive on a std::string assignment once its files share a batch.
set(COUPLET_TEST_ONE_BY_ONE host/scenario shared/planner shared/union host/run/unit)

foreach(d ${COUPLET_TEST_DIRS})
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${d})
  string(REPLACE "/" "_" name ${rel})
  set(target test_${name})
  file(GLOB srcs CONFIGURE_DEPENDS ${d}/*_test.cpp)
  add_executable(${target} ${srcs} $<TARGET_OBJECTS:couplet_doctest_main>)
  if(NOT rel IN_LIST COUPLET_TEST_ONE_BY_ONE)
    couplet_unity(${target} 8)
  endif()
  target_link_libraries(${target} PRIVATE doctest::doctest couplet_host couplet_firmware)
  target_compile_definitions(${target} PRIVATE
    COUPLET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    COUPLET_BINARY_DIR="${PROJECT_BINARY_DIR}"
    COUPLET_CLI="$<TARGET_FILE:couplet>"
    COUPLET_AGENT="$<TARGET_FILE:couplet-agent>")
  add_dependencies(${target} couplet couplet-agent)
  # A folder may ask for a label (e.g. integration, browser) with a LABEL file.
  set(label unit)
  if(EXISTS ${d}/LABEL)
    file(READ ${d}/LABEL label)
    string(STRIP "${label}" label)
  endif()
  add_test(NAME ${name} COMMAND ${target} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES LABELS "${label}" TIMEOUT 900)
endforeach()

# Extra CTest entries (scripts, browser tests) live in tests/extra.cmake when present.
include(${CMAKE_CURRENT_SOURCE_DIR}/extra.cmake OPTIONAL)

# Every document the tree cites exists, with the sections cited (scripts/check_citations.py).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(COUPLET_PYTHON3 ${Python3_EXECUTABLE})
else()
  set(COUPLET_PYTHON3 python3)  # the test then fails, naming what is missing
endif()
add_test(NAME citations
         COMMAND ${COUPLET_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check_citations.py
                 ${PROJECT_SOURCE_DIR})
add_test(NAME citations_selftest
         COMMAND ${COUPLET_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check_citations.py --self-test)
set_tests_properties(citations citations_selftest PROPERTIES LABELS unit TIMEOUT 60)
