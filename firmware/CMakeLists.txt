# The agent runtime `couplet-agent`: one process per robot, fixed capacities, no heap after boot.
# firmware/app/ belongs to the executable only: it replaces the C allocator with a counting one,
# which a library linked into the test programs must not do.
file(GLOB_RECURSE COUPLET_FIRMWARE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER COUPLET_FIRMWARE_SOURCES EXCLUDE REGEX "/firmware/(main\\.cpp$|app/)")
add_library(couplet_firmware STATIC ${COUPLET_FIRMWARE_SOURCES})
couplet_unity(couplet_firmware 8)
target_link_libraries(couplet_firmware PUBLIC couplet_shared Boost::boost Threads::Threads)

file(GLOB COUPLET_AGENT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(couplet-agent main.cpp ${COUPLET_AGENT_APP_SOURCES})
target_link_libraries(couplet-agent PRIVATE couplet_firmware)
