add_executable(gda_util_tests strings_test.cc crypto_test.cc)
target_link_libraries(gda_util_tests PRIVATE gda_util GTest::gtest_main)
gtest_discover_tests(gda_util_tests PROPERTIES LABELS unit)
