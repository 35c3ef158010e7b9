# Code both the host and the firmware compile: no exceptions, no heap after setup.
file(GLOB_RECURSE COUPLET_SHARED_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(couplet_shared STATIC ${COUPLET_SHARED_SOURCES})
target_include_directories(couplet_shared PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(couplet_shared PUBLIC PkgConfig::SODIUM)
