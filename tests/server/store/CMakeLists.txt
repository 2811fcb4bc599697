add_executable(gda_store_tests migrations_test.cc store_writer_test.cc integrity_test.cc turn_record_test.cc turn_deltas_test.cc
               wal_write_buffer_test.cc)
target_link_libraries(gda_store_tests PRIVATE gda_store GTest::gtest_main)
target_compile_definitions(gda_store_tests PRIVATE GDA_TEST_MIGRATIONS_DIR="${PROJECT_SOURCE_DIR}/migrations")
gtest_discover_tests(gda_store_tests PROPERTIES LABELS db)
# The learning tables' half of the store (study import, conversations for retraining).
add_executable(gda_store_learning_tests study_import_test.cc)
target_link_libraries(gda_store_learning_tests PRIVATE gda_store_learning GTest::gtest_main)
target_compile_definitions(gda_store_learning_tests PRIVATE GDA_TEST_MIGRATIONS_DIR="${PROJECT_SOURCE_DIR}/migrations"
                           GDA_TEST_FIXTURES_DIR="${GDA_TEST_FIXTURES_DIR}")
gtest_discover_tests(gda_store_learning_tests PROPERTIES LABELS db)
