# Extra CTest entries that are not doctest folders.
include(${CMAKE_CURRENT_LIST_DIR}/fuzz/fuzz.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/browser/browser.cmake)

# The longest suites start first when CTest runs two at a time, so none is left alone at the
# end. A sanitized build (scripts/test.sh's second and third passes) runs the chaos soak over
# 720 simulated seconds instead of 3000: still one failure a minute, every check scaled
# (tests/host/run/soak/soak_test.cpp); the other cases keep their Release lengths.
set(cost 1000)
foreach(t host_run_soak host_run integration_trust integration_endpoints firmware_agent
          host_run_bench integration_durable)
  if(TEST ${t})
    set_tests_properties(${t} PROPERTIES COST ${cost})
  endif()
  math(EXPR cost "${cost} - 100")
endforeach()
if(COUPLET_SANITIZE OR COUPLET_SANITIZE_THREAD)
  set_tests_properties(host_run_soak PROPERTIES ENVIRONMENT "COUPLET_SOAK_SECONDS=720")
endif()

# The scenarios in configs/ (label `scripts`): each one loads and checks with `couplet check`
# (exit 0, no warnings; none of them is meant to be refused), each one matches configs/schema.json
# by an independent validator (scripts/scenario_lint.py, python3-jsonschema), and the generated
# ones are what their generators print today (scripts/gen_configs.sh --check, which also checks
# every generated scenario with `couplet check`).
file(GLOB COUPLET_CONFIGS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/configs/*.json)
list(REMOVE_ITEM COUPLET_CONFIGS ${PROJECT_SOURCE_DIR}/configs/schema.json)
foreach(cfg ${COUPLET_CONFIGS})
  get_filename_component(cfg_name ${cfg} NAME_WE)
  add_test(NAME config_check_${cfg_name} COMMAND $<TARGET_FILE:couplet> check ${cfg}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(config_check_${cfg_name} PROPERTIES LABELS scripts TIMEOUT 120
                       FAIL_REGULAR_EXPRESSION "warning:")
endforeach()
add_test(NAME config_schema COMMAND ${PROJECT_SOURCE_DIR}/scripts/scenario_lint.py --quiet
                                    ${COUPLET_CONFIGS}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(config_schema PROPERTIES LABELS scripts TIMEOUT 120 SKIP_RETURN_CODE 77)
# The validator is not vacuous: a misspelt key is refused at its JSON path.
add_test(NAME config_schema_refuses
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/scenario_lint.py
                 ${PROJECT_SOURCE_DIR}/tests/data/scenario/unknown_key.json
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(config_schema_refuses PROPERTIES LABELS scripts TIMEOUT 120
                     SKIP_RETURN_CODE 77
                     PASS_REGULAR_EXPRESSION "unknown_key.json: /groups/0: .*'sped' was unexpected")
add_test(NAME configs_generated COMMAND ${PROJECT_SOURCE_DIR}/scripts/gen_configs.sh --check
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(configs_generated PROPERTIES LABELS scripts TIMEOUT 300
                     ENVIRONMENT "COUPLET=$<TARGET_FILE:couplet>")

# The collaboration protocol model-checked (spec/, label `spec`; docs/protocol-model.md): the
# model's constants are the code's, and Spin finds no counterexample to safety or an invalid end
# state, without failures and with one crash or break (and the inheritance of a failed
# requester's task, and its Return), nor to liveness under weak fairness. Skipped (77)
# without spin.
add_test(NAME spec_constants COMMAND ${PROJECT_SOURCE_DIR}/spec/check_constants.sh)
set_tests_properties(spec_constants PROPERTIES LABELS spec TIMEOUT 60)
add_test(NAME spec_constants_refuses
         COMMAND sh -c "sed 's/^#define HEARTBEAT_MISSES 3/#define HEARTBEAT_MISSES 4/' spec/protocol.pml > \"$1\" && ! spec/check_constants.sh \"$1\""
                 sh ${CMAKE_CURRENT_BINARY_DIR}/spec_constants_refuses.pml
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(spec_constants_refuses PROPERTIES LABELS spec TIMEOUT 60)
foreach(check core failures liveness return)
  add_test(NAME spec_protocol_${check} COMMAND ${PROJECT_SOURCE_DIR}/spec/check.sh ${check})
  set_tests_properties(spec_protocol_${check} PROPERTIES LABELS spec TIMEOUT 300
                       SKIP_RETURN_CODE 77)
endforeach()
# The model with look_ahead as it was before it waited for a give-back: Spin must find the new
# request for a task given back (the counterexample the fix in firmware/core/agent.cpp answers).
add_test(NAME spec_protocol_old_look_ahead
         COMMAND ${PROJECT_SOURCE_DIR}/spec/check.sh old-look-ahead)
set_tests_properties(spec_protocol_old_look_ahead PROPERTIES LABELS spec TIMEOUT 300
                     PASS_REGULAR_EXPRESSION "assertion violated  !\\(gb\\[me\\]\\)"
                     SKIP_RETURN_CODE 77)

# `couplet translate --spin` checked by Spin (tests/host/automata/spin, label `spec`): skipped (77)
# without spin.
if(TEST host_automata_spin)
  set_tests_properties(host_automata_spin PROPERTIES SKIP_RETURN_CODE 77)
endif()

include(${CMAKE_CURRENT_LIST_DIR}/package/package.cmake)
