add_executable(gda_perception_tests concept_model_test.cc concept_store_test.cc evaluation_test.cc label_set_test.cc
               votes_test.cc
               metrics_test.cc)
target_link_libraries(gda_perception_tests PRIVATE gda_perception GTest::gtest_main)
target_compile_definitions(gda_perception_tests PRIVATE GDA_TEST_DATA_DIR="${GDA_TEST_DATA_DIR}"
                           GDA_TEST_FIXTURES_DIR="${GDA_TEST_FIXTURES_DIR}")
gtest_discover_tests(gda_perception_tests PROPERTIES LABELS unit)
