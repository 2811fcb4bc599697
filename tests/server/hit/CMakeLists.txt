# Unit tests of server/hit, the fake-agent server the integration tests drive,
# and the integration tests themselves (node + ws against real processes).
add_executable(gda_hit_tests completion_code_test.cc hit_plan_test.cc secret_test.cc address_rate_limiter_test.cc work_check_test.cc client_error_test.cc
               admin_api_test.cc hit_service_test.cc hit_text_test.cc
               agent_registry_test.cc)
target_link_libraries(gda_hit_tests PRIVATE gda_hit GTest::gtest_main)
gtest_discover_tests(gda_hit_tests PROPERTIES LABELS unit)

add_executable(gda_stored_turn_tests stored_turn_test.cc)
target_link_libraries(gda_stored_turn_tests PRIVATE gda_hit GTest::gtest_main)
target_compile_definitions(gda_stored_turn_tests PRIVATE GDA_TEST_DATA_DIR="${GDA_TEST_DATA_DIR}"
                           GDA_TEST_HITS_DIR="${PROJECT_SOURCE_DIR}/hits" GDA_TEST_FIXTURES_DIR="${GDA_TEST_FIXTURES_DIR}")
gtest_discover_tests(gda_stored_turn_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(gda_fake_serve fake_serve_main.cc)
target_link_libraries(gda_fake_serve PRIVATE gda_hit)
set_target_properties(gda_fake_serve PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

find_program(GDA_NODE_E2E node)
if(GDA_NODE_E2E AND EXISTS ${PROJECT_SOURCE_DIR}/node_modules/ws)
  add_test(NAME hit.e2e_whole_hit
           COMMAND ${GDA_NODE_E2E} ${CMAKE_CURRENT_SOURCE_DIR}/hit_e2e_test.mjs $<TARGET_FILE:gda> $<TARGET_FILE:gda_fake_serve>)
  set_tests_properties(hit.e2e_whole_hit PROPERTIES LABELS e2e TIMEOUT 120)
  add_test(NAME hit.e2e_real_agent
           COMMAND ${GDA_NODE_E2E} ${CMAKE_CURRENT_SOURCE_DIR}/real_agent_e2e_test.mjs $<TARGET_FILE:gda>)
  set_tests_properties(hit.e2e_real_agent PROPERTIES LABELS e2e TIMEOUT 180)
  add_test(NAME hit.e2e_integrity
           COMMAND ${GDA_NODE_E2E} ${CMAKE_CURRENT_SOURCE_DIR}/integrity_e2e_test.mjs $<TARGET_FILE:gda> $<TARGET_FILE:gda_fake_serve>)
  set_tests_properties(hit.e2e_integrity PROPERTIES LABELS e2e TIMEOUT 120)
  add_test(NAME hit.e2e_pilot
           COMMAND ${GDA_NODE_E2E} ${CMAKE_CURRENT_SOURCE_DIR}/pilot_e2e_test.mjs $<TARGET_FILE:gda> $<TARGET_FILE:gda_fake_serve>)
  set_tests_properties(hit.e2e_pilot PROPERTIES LABELS e2e TIMEOUT 120)
  add_test(NAME hit.e2e_browser_headers
           COMMAND ${GDA_NODE_E2E} ${CMAKE_CURRENT_SOURCE_DIR}/browser_headers_e2e_test.mjs $<TARGET_FILE:gda_fake_serve>)
  set_tests_properties(hit.e2e_browser_headers PROPERTIES LABELS e2e TIMEOUT 60)
  add_test(NAME hit.e2e_crash_campaign
           COMMAND ${GDA_NODE_E2E} ${CMAKE_CURRENT_SOURCE_DIR}/crash_campaign_e2e_test.mjs $<TARGET_FILE:gda>
                   $<TARGET_FILE:gda_fake_serve> 12 6)
  set_tests_properties(hit.e2e_crash_campaign PROPERTIES LABELS e2e TIMEOUT 180)
  add_test(NAME hit.e2e_work_rule
           COMMAND ${GDA_NODE_E2E} ${CMAKE_CURRENT_SOURCE_DIR}/work_rule_e2e_test.mjs $<TARGET_FILE:gda>)
  set_tests_properties(hit.e2e_work_rule PROPERTIES LABELS e2e TIMEOUT 180)
else()
  message(WARNING "hit e2e tests skipped: run scripts/install-deps.sh (needs node and the ws package)")
endif()
