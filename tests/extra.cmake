# Extra CTest entries that are not doctest folders.
include(${CMAKE_CURRENT_LIST_DIR}/fuzz/fuzz.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/browser/browser.cmake)
