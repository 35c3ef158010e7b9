# The agent runtime `couplet-agent`: one process per robot, fixed capacities, no heap after boot.
file(GLOB_RECURSE COUPLET_FIRMWARE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER COUPLET_FIRMWARE_SOURCES EXCLUDE REGEX "/firmware/main\\.cpp$")
add_library(couplet_firmware STATIC ${COUPLET_FIRMWARE_SOURCES})
target_link_libraries(couplet_firmware PUBLIC couplet_shared Boost::boost Threads::Threads)

add_executable(couplet-agent main.cpp)
target_link_libraries(couplet-agent PRIVATE couplet_firmware)
