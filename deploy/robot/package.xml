<?xml version="1.0"?>
<!-- Lets roslaunch find gda-robot-bridge in this folder (see gda_robot_bridge.launch). -->
<package format="2">
  <name>gda_robot_bridge</name>
  <version>0.1.0</version>
  <description>gda's robot bridge: a ROS 1 node that is a client of gda serve.</description>
  <maintainer email="gda@localhost">gda</maintainer>
  <license>MIT</license>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>actionlib</depend>
  <depend>move_base_msgs</depend>
</package>
