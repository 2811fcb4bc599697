add_executable(gda_dialog_tests agent_model_test.cc belief_state_test.cc command_eval_test.cc dialog_io_test.cc parse_cache_test.cc policy_test.cc task_dialog_test.cc word_relations_test.cc)
target_link_libraries(gda_dialog_tests PRIVATE gda_dialog GTest::gtest_main)
target_compile_definitions(gda_dialog_tests PRIVATE GDA_TEST_DATA_DIR="${GDA_TEST_DATA_DIR}"
                           GDA_TEST_HITS_DIR="${PROJECT_SOURCE_DIR}/hits" GDA_TEST_FIXTURES_DIR="${GDA_TEST_FIXTURES_DIR}")
gtest_discover_tests(gda_dialog_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
