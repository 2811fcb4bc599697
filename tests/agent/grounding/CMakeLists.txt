add_executable(gda_grounding_tests grounder_test.cc knowledge_base_test.cc)
target_link_libraries(gda_grounding_tests PRIVATE gda_grounding GTest::gtest_main)
target_compile_definitions(gda_grounding_tests PRIVATE GDA_TEST_DATA_DIR="${GDA_TEST_DATA_DIR}")
gtest_discover_tests(gda_grounding_tests PROPERTIES LABELS unit)

# Real commands through the Initial agent's parser and the grounder (builds the agent, ~2 s).
add_executable(gda_command_grounding_tests command_grounding_test.cc)
target_link_libraries(gda_command_grounding_tests PRIVATE gda_dialog GTest::gtest_main)
target_compile_definitions(gda_command_grounding_tests PRIVATE GDA_TEST_DATA_DIR="${GDA_TEST_DATA_DIR}"
                           GDA_TEST_HITS_DIR="${PROJECT_SOURCE_DIR}/hits" GDA_TEST_FIXTURES_DIR="${GDA_TEST_FIXTURES_DIR}")
gtest_discover_tests(gda_command_grounding_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
