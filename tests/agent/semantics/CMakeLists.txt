add_executable(gda_semantics_tests
  ontology_test.cc
  term_test.cc)
target_link_libraries(gda_semantics_tests PRIVATE gda_semantics GTest::gtest_main)
target_compile_definitions(gda_semantics_tests PRIVATE GDA_TEST_DATA_DIR="${GDA_TEST_DATA_DIR}")
gtest_discover_tests(gda_semantics_tests PROPERTIES LABELS unit)
