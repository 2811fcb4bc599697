add_executable(gda_http_tests static_files_test.cc http_server_test.cc websocket_util_test.cc connection_limits_test.cc)
target_link_libraries(gda_http_tests PRIVATE gda_http GTest::gtest_main)
target_compile_definitions(gda_http_tests PRIVATE GDA_TEST_WEB_DIR="${PROJECT_SOURCE_DIR}/web"
                           GDA_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
gtest_discover_tests(gda_http_tests PROPERTIES LABELS unit)

# The limits against the real server with raw sockets (node): HEAD, 414/431/408,
# connection caps, descriptor exhaustion, 2,000 hostile partial frames. The
# server is gda_fake_serve, defined in tests/server/hit (read after this folder).
find_program(GDA_NODE_HTTP_E2E node)
if(GDA_NODE_HTTP_E2E AND EXISTS ${PROJECT_SOURCE_DIR}/node_modules/ws AND
   (NOT GDA_TEST_DIRS OR "server/hit" IN_LIST GDA_TEST_DIRS))
  add_test(NAME http.e2e_limits
           COMMAND ${GDA_NODE_HTTP_E2E} ${CMAKE_CURRENT_SOURCE_DIR}/limits_e2e_test.mjs $<TARGET_FILE:gda_fake_serve>)
  add_test(NAME http.e2e_pending_frames
           COMMAND ${GDA_NODE_HTTP_E2E} ${CMAKE_CURRENT_SOURCE_DIR}/pending_frames_e2e_test.mjs $<TARGET_FILE:gda_fake_serve>)
  set_tests_properties(http.e2e_limits http.e2e_pending_frames PROPERTIES LABELS e2e TIMEOUT 120)
endif()
