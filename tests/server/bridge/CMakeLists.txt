# The robot bridge: unit tests of its ROS-free core, and with ROS present an
# end-to-end run against a real roscpp master, a scripted robot-world node and
# a real gda serve.
add_executable(gda_bridge_tests speech_text_test.cc spoken_input_test.cc action_plan_test.cc session_test.cc
               espeak_robot_test.cc)
target_link_libraries(gda_bridge_tests PRIVATE gda_bridge_core GTest::gtest_main)
target_compile_definitions(gda_bridge_tests PRIVATE GDA_TEST_DATA_DIR="${GDA_TEST_DATA_DIR}")
gtest_discover_tests(gda_bridge_tests PROPERTIES LABELS unit)

get_property(GDA_BRIDGE_WITH_ROS GLOBAL PROPERTY GDA_BRIDGE_WITH_ROS)
if(GDA_BRIDGE_WITH_ROS)
  add_executable(gda_robot_world_node robot_world_node.cc)
  target_link_libraries(gda_robot_world_node PRIVATE PkgConfig::GDA_ROS nlohmann_json::nlohmann_json)
endif()

# End to end over ROS (label e2e): skipped (exit 77) only where rosmaster is missing.
if(GDA_BRIDGE_WITH_ROS)
  foreach(fault server_kill master_restart)
    add_test(NAME bridge.e2e_ros_${fault}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bridge_ros_e2e_test.sh $<TARGET_FILE:gda> $<TARGET_FILE:gda-robot-bridge>
                     $<TARGET_FILE:gda_robot_world_node> ${GDA_TEST_DATA_DIR}/office/room_poses.txt ${fault})
    set_tests_properties(bridge.e2e_ros_${fault} PROPERTIES LABELS e2e TIMEOUT 180 SKIP_RETURN_CODE 77)
  endforeach()
else()
  message(STATUS "bridge.e2e_ros_*: not registered, this build has no ROS (install libroscpp-dev etc.)")
endif()

add_test(NAME bridge.deploy_robot COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deploy_robot_test.sh $<TARGET_FILE:gda-robot-bridge>)
set_tests_properties(bridge.deploy_robot PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
