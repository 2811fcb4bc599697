<!-- The robot bridge in a ROS 1 launch: remap the bridge's topics onto the
     robot's ASR, TTS, pointing and arm nodes, and name the table's objects.
     roslaunch finds the node through package.xml beside this file: put this
     folder on ROS_PACKAGE_PATH and link /opt/gda/build/gda-robot-bridge into
     it (gda is built with CMake, not catkin). -->
<launch>
  <arg name="server" default="127.0.0.1:8080"/>
  <arg name="table_objects" default="3,7,18"/>
  <arg name="tts" default="none"/>
  <node pkg="gda_robot_bridge" type="gda-robot-bridge" name="gda_robot_bridge" output="screen" required="false"
        respawn="true" respawn_delay="2"
        args="--server $(arg server) --tts $(arg tts) --room-poses /opt/gda/data/office/room_poses.txt">
    <param name="table_objects" value="$(arg table_objects)"/>
    <remap from="~transcript" to="/asr/transcript"/>
    <remap from="~say" to="/tts/say"/>
    <remap from="~pointed" to="/perception/pointed_object"/>
    <remap from="~grasp_request" to="/arm/grasp_request"/>
    <remap from="~hand_over_request" to="/arm/hand_over_request"/>
    <remap from="~place_request" to="/arm/place_request"/>
    <remap from="~manipulation_result" to="/arm/result"/>
  </node>
</launch>
