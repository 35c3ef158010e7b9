cmake_minimum_required(VERSION 3.25)
project(couplet VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(COUPLET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(COUPLET_SANITIZE_THREAD "Build with ThreadSanitizer (not with COUPLET_SANITIZE)" OFF)
option(COUPLET_WERROR "Treat warnings as errors" OFF)
option(COUPLET_PYTHON "Build the Python module when python3-dev and pybind11-dev are present" ON)
option(COUPLET_UNITY "Compile the host, the firmware and the tests in batches of sources (unity build)" ON)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(COUPLET_WERROR)
  add_compile_options(-Werror)
endif()
if(COUPLET_SANITIZE)
  # Not `vptr`: the firmware is built without RTTI (below), so its objects carry no type
  # information for the check to read when code built with RTTI (the tests) touches them.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()
if(COUPLET_SANITIZE_THREAD)
  if(COUPLET_SANITIZE)
    message(FATAL_ERROR "COUPLET_SANITIZE_THREAD and COUPLET_SANITIZE exclude each other")
  endif()
  # -Wno-tsan: Boost.Asio's fenced blocks (std::atomic_thread_fence after a handler) are the only
  # fences in the program and TSan does not model fences; GCC warns once per handler type. The
  # handlers' hand-over is also ordered by the scheduler's mutex, which TSan does see.
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -Wno-tsan)
  add_link_options(-fsanitize=thread)
endif()

# A sanitized build is optimised a little and keeps line tables only, whatever the build type:
# at -O0 the instrumented agents and runs are several times slower (the process suites would not
# fit the test command's time), and -O1 -g1 also compiles faster than -O0 -g. Reports still name
# file and line; -fno-omit-frame-pointer keeps their stacks whole.
# At -O1 with the sanitizers' instrumentation GCC 12 reports two kinds of false positive from
# code it inlines: maybe-uninitialized inside <regex>'s std::function, and mismatched-new-delete
# for the tests' counting operator new (malloc-backed, freed with free on purpose).
if(COUPLET_SANITIZE OR COUPLET_SANITIZE_THREAD)
  add_compile_options(-O1 -g1 -Wno-maybe-uninitialized -Wno-mismatched-new-delete)
endif()

# Debian's interpreter when there is one: a pyenv or venv `python3` earlier on PATH has neither
# python3-dev nor the Debian packages the Python module and its tests use.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python 3 interpreter")
endif()
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(doctest REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)

# The version string every binary reports.
configure_file(shared/core/version.h.in ${CMAKE_BINARY_DIR}/generated/couplet/version.h @ONLY)

# What the firmware rules (fixed capacities, errors as values) mean for the compiler: code the
# agent runs neither throws nor asks for run-time type information. Applied to shared/ and
# firmware/ only; the host and the tests keep exceptions, and include shared/ headers freely.
# Asio names its services by typeid with RTTI and by a static id without; code built both ways
# in one program (the tests link the firmware and the host) must agree, or one io_context
# would hold two registries' worth of services. Every target uses the static id.
add_compile_definitions(BOOST_ASIO_NO_TYPEID)
function(couplet_firmware_rules target)
  target_compile_options(${target} PRIVATE -fno-exceptions -fno-rtti)
endfunction()

# Most of a host source's compile time goes to the headers it includes (the standard library,
# nlohmann/json, Eigen, Asio): a unity build compiles a batch of sources as one file, so those
# headers are read once per batch instead of once per source. Sources keep their file-local
# helpers distinct across a folder so that any batching compiles. COUPLET_UNITY=OFF compiles
# one source at a time (a compiler message then names the source itself).
function(couplet_unity target batch)
  if(COUPLET_UNITY)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${batch})
  endif()
endfunction()

include(GNUInstallDirs)
add_subdirectory(shared)
add_subdirectory(host)
add_subdirectory(firmware)
couplet_firmware_rules(couplet_firmware)
couplet_firmware_rules(couplet-agent)

# What `cmake --install` puts where (cmake/install.cmake) and the Debian package (cmake/package.cmake).
include(cmake/install.cmake)
include(cmake/package.cmake)

enable_testing()
add_subdirectory(tests)
# `import couplet` (python/), when Python's development headers and pybind11 are present.
add_subdirectory(python)
