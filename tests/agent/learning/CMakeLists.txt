# Tests of agent/learning; one source per line, append.
add_executable(gda_learning_tests
  descriptions_test.cc
  latent_search_test.cc
  pair_induction_test.cc
  retrainer_test.cc
  study_log_test.cc
  word_concepts_test.cc
  word_kinds_test.cc
)
target_link_libraries(gda_learning_tests PRIVATE gda_learning GTest::gtest_main)
target_compile_definitions(gda_learning_tests PRIVATE GDA_TEST_DATA_DIR="${GDA_TEST_DATA_DIR}"
                           GDA_TEST_HITS_DIR="${PROJECT_SOURCE_DIR}/hits" GDA_TEST_FIXTURES_DIR="${GDA_TEST_FIXTURES_DIR}")
gtest_discover_tests(gda_learning_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
