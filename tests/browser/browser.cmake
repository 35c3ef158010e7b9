# The report in a real browser (label `browser`): scripts/browser-test.sh makes a short depot run
# with the simulator fixture below, writes its report with `couplet report` and drives headless
# Chromium through chromedriver (tests/browser/report_check.js, Node's built-in modules only).
add_executable(couplet_make_rundir ${CMAKE_CURRENT_LIST_DIR}/make_rundir.cpp)
target_link_libraries(couplet_make_rundir PRIVATE doctest::doctest couplet_host couplet_firmware)
add_test(NAME browser_report
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/browser-test.sh $<TARGET_FILE:couplet>
                 $<TARGET_FILE:couplet_make_rundir> ${PROJECT_BINARY_DIR}/browser
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(browser_report PROPERTIES LABELS browser TIMEOUT 900)
