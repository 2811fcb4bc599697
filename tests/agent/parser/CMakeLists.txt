add_executable(gda_parser_tests
  category_test.cc
  cky_parser_test.cc
  golden_parse_test.cc
  lexicon_test.cc
  model_test.cc
  tokenizer_test.cc
  word_vectors_test.cc)
target_link_libraries(gda_parser_tests PRIVATE gda_parser nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(gda_parser_tests PRIVATE
  GDA_TEST_DATA_DIR="${GDA_TEST_DATA_DIR}"
  GDA_TEST_FIXTURES_DIR="${GDA_TEST_FIXTURES_DIR}")
gtest_discover_tests(gda_parser_tests PROPERTIES LABELS unit)
