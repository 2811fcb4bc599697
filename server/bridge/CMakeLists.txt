# The robot bridge. gda_bridge_core is ROS-free (protocol session, speech
# rewriting, spoken input, action planning, the terminal robot) and always
# builds; Beast is confined to ws_link.cc. The ROS layer joins only when
# pkg-config finds ROS 1 (Debian's libroscpp-dev etc.); nothing else in the
# build depends on ROS.
add_library(gda_bridge_core STATIC agent_turn.cc speech_text.cc spoken_input.cc action_plan.cc session.cc sim_robot.cc
            espeak_robot.cc)
target_link_libraries(gda_bridge_core PUBLIC gda_util nlohmann_json::nlohmann_json spdlog::spdlog)
add_library(gda_bridge_ws STATIC ws_link.cc)
target_link_libraries(gda_bridge_ws PUBLIC gda_bridge_core Boost::headers Threads::Threads)

find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(GDA_ROS QUIET IMPORTED_TARGET GLOBAL roscpp std_msgs actionlib actionlib_msgs move_base_msgs)
endif()
# The flags parser of the gda command, compiled in rather than linked: its
# library pulls the world loaders (OpenCV), which the bridge has no use for.
add_executable(gda-robot-bridge bridge_main.cc ${PROJECT_SOURCE_DIR}/server/cli/flags.cc)
set_target_properties(gda-robot-bridge PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(gda-robot-bridge PRIVATE gda_bridge_ws)
if(GDA_ROS_FOUND)
  target_sources(gda-robot-bridge PRIVATE ros_robot.cc)
  target_link_libraries(gda-robot-bridge PRIVATE PkgConfig::GDA_ROS)
  target_compile_definitions(gda-robot-bridge PRIVATE GDA_BRIDGE_WITH_ROS=1)
  set_property(GLOBAL PROPERTY GDA_BRIDGE_WITH_ROS ON)
  message(STATUS "gda-robot-bridge: with ROS 1 (roscpp ${GDA_ROS_roscpp_VERSION})")
else()
  message(STATUS "gda-robot-bridge: without ROS (pkg-config found no roscpp); only --sim")
endif()
