add_executable(gda_cli_tests flags_test.cc)
target_link_libraries(gda_cli_tests PRIVATE gda_cli_flags GTest::gtest_main)
gtest_discover_tests(gda_cli_tests PROPERTIES LABELS unit)

# The real binary, run the way a user runs it.
add_test(NAME cli.world_summary COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/world_command_test.sh $<TARGET_FILE:gda>)
add_test(NAME cli.serve_healthz COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/serve_healthz_test.sh $<TARGET_FILE:gda>)
set_tests_properties(cli.world_summary PROPERTIES LABELS unit)
set_tests_properties(cli.serve_healthz PROPERTIES LABELS e2e TIMEOUT 60)
add_test(NAME cli.eval_parser COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/eval_parser_command_test.sh $<TARGET_FILE:gda>)
set_tests_properties(cli.eval_parser PROPERTIES LABELS unit TIMEOUT 60)
add_test(NAME cli.similar COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/similar_command_test.sh $<TARGET_FILE:gda>)
set_tests_properties(cli.similar PROPERTIES LABELS unit TIMEOUT 60)
