add_executable(gda_world_tests csv_reader_test.cc office_test.cc objects_test.cc world_test.cc broken_files_test.cc
               world_lexicon_test.cc)
target_link_libraries(gda_world_tests PRIVATE gda_world GTest::gtest_main)
target_compile_definitions(gda_world_tests PRIVATE GDA_TEST_DATA_DIR="${GDA_TEST_DATA_DIR}"
                           GDA_TEST_HITS_DIR="${PROJECT_SOURCE_DIR}/hits")
gtest_discover_tests(gda_world_tests PROPERTIES LABELS unit)
