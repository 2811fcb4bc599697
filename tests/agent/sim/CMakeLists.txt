add_executable(gda_sim_tests simulation_test.cc worker_model_test.cc)
target_link_libraries(gda_sim_tests PRIVATE gda_sim GTest::gtest_main)
target_compile_definitions(gda_sim_tests PRIVATE GDA_TEST_DATA_DIR="${GDA_TEST_DATA_DIR}"
                           GDA_TEST_HITS_DIR="${PROJECT_SOURCE_DIR}/hits" GDA_TEST_FIXTURES_DIR="${GDA_TEST_FIXTURES_DIR}")
gtest_discover_tests(gda_sim_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
