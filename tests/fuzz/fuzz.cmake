# The decoders' bounded fuzz runs (label `fuzz`), registered when clang++-14 is installed:
# scripts/fuzz.sh builds the libFuzzer harnesses (tests/fuzz/*_fuzz.cpp) with clang itself,
# whatever compiler CMake uses. `fuzz_build` builds them all once; then each harness runs for
# COUPLET_FUZZ_SECONDS on its seed corpus (tests/fuzz/seeds/<name>/) and prints its executions
# per second and total.
option(COUPLET_FUZZ "Register the decoder fuzz runs in CTest when clang++-14 is available" ON)
set(COUPLET_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz harness runs in the test suite")
if(COUPLET_FUZZ)
  find_program(COUPLET_FUZZ_CLANGXX clang++-14)
  if(COUPLET_FUZZ_CLANGXX)
    set(fuzz_env "COUPLET_FUZZ_CXX=${COUPLET_FUZZ_CLANGXX}")
    add_test(NAME fuzz_build COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh 0
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(fuzz_build PROPERTIES LABELS fuzz TIMEOUT 1200 ENVIRONMENT "${fuzz_env}"
                         FIXTURES_SETUP couplet_fuzz)
    file(GLOB fuzz_harnesses CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/*_fuzz.cpp)
    foreach(h ${fuzz_harnesses})
      get_filename_component(h ${h} NAME_WE)
      string(REGEX REPLACE "_fuzz$" "" h ${h})
      add_test(NAME ${h}_fuzz
               COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh --run ${COUPLET_FUZZ_SECONDS} ${h}
               WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
      set_tests_properties(${h}_fuzz PROPERTIES LABELS fuzz TIMEOUT 300
                           ENVIRONMENT "${fuzz_env}" FIXTURES_REQUIRED couplet_fuzz)
    endforeach()
  endif()
endif()
