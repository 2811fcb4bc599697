# The robot bridge: unit tests of its ROS-free core, and with ROS present an
# end-to-end run against a real roscpp master, a scripted robot-world node and
# a real gda serve.
add_executable(gda_bridge_tests speech_text_test.cc spoken_input_test.cc action_plan_test.cc session_test.cc)
target_link_libraries(gda_bridge_tests PRIVATE gda_bridge_core GTest::gtest_main)
target_compile_definitions(gda_bridge_tests PRIVATE GDA_TEST_DATA_DIR="${GDA_TEST_DATA_DIR}")
gtest_discover_tests(gda_bridge_tests PROPERTIES LABELS unit)
