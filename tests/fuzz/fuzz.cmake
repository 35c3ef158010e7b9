# The wire decoder's bounded fuzz run (label `fuzz`), registered when clang++-14 is installed:
# scripts/fuzz.sh builds the libFuzzer harness with clang itself, whatever compiler CMake uses.
option(COUPLET_FUZZ "Register the wire fuzz run in CTest when clang++-14 is available" ON)
if(COUPLET_FUZZ)
  find_program(COUPLET_FUZZ_CLANGXX clang++-14)
  if(COUPLET_FUZZ_CLANGXX)
    add_test(NAME wire_fuzz COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh 20
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(wire_fuzz PROPERTIES LABELS fuzz TIMEOUT 600
                         ENVIRONMENT "COUPLET_FUZZ_CXX=${COUPLET_FUZZ_CLANGXX}")
  endif()
endif()
