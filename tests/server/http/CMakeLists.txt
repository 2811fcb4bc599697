add_executable(gda_http_tests static_files_test.cc http_server_test.cc websocket_util_test.cc)
target_link_libraries(gda_http_tests PRIVATE gda_http GTest::gtest_main)
target_compile_definitions(gda_http_tests PRIVATE GDA_TEST_WEB_DIR="${PROJECT_SOURCE_DIR}/web"
                           GDA_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
gtest_discover_tests(gda_http_tests PROPERTIES LABELS unit)
