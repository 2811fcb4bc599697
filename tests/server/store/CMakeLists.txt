add_executable(gda_store_tests migrations_test.cc store_writer_test.cc)
target_link_libraries(gda_store_tests PRIVATE gda_store GTest::gtest_main)
target_compile_definitions(gda_store_tests PRIVATE GDA_TEST_MIGRATIONS_DIR="${PROJECT_SOURCE_DIR}/migrations")
gtest_discover_tests(gda_store_tests PROPERTIES LABELS db)
