# The host CLI `couplet`. Everything but host/cli/ is a library the tests link against;
# host/cli/ holds one file per command, each registering itself with the dispatcher.
file(GLOB_RECURSE COUPLET_HOST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER COUPLET_HOST_SOURCES EXCLUDE REGEX "/host/cli/")
add_library(couplet_host STATIC ${COUPLET_HOST_SOURCES})
couplet_unity(couplet_host 8)
# The third-party and standard headers most of host/ includes, parsed once for the library
# (CMAKE_DISABLE_PRECOMPILE_HEADERS=ON parses them in every source instead).
target_precompile_headers(couplet_host PRIVATE <nlohmann/json.hpp> <Eigen/Core> <algorithm>
                          <filesystem> <iostream> <map> <optional> <sstream> <string> <vector>)
target_link_libraries(couplet_host PUBLIC couplet_shared Eigen3::Eigen nlohmann_json::nlohmann_json
                                          Boost::boost Threads::Threads)
# ROS and Open-RMF maps (host/scenario/ros_map.h, rmf_graph.h): YAML and PNG readers.
find_package(yaml-cpp 0.6 REQUIRED)
find_package(PNG REQUIRED)
target_link_libraries(couplet_host PRIVATE yaml-cpp PNG::PNG)

file(GLOB COUPLET_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(couplet ${COUPLET_CLI_SOURCES})
couplet_unity(couplet 8)
target_precompile_headers(couplet PRIVATE <boost/program_options.hpp> <nlohmann/json.hpp>
                          <Eigen/Core> <iostream> <string> <vector>)
target_link_libraries(couplet PRIVATE couplet_host Boost::program_options)
