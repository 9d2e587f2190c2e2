<?xml version="1.0"?>
<!-- One stamp_bridge in namespace robot_<robot>: /robot_a/gait_command, /robot_a/chromosome,
     /robot_a/box_contact in; /robot_a/activation_frame and /diagnostics out. Its team topic is
     remapped to the evolver's /best_team (the bridge runs its own robot's chromosome of it).
       ros2 launch servobot_bridge robot.launch.xml robot:=b port:=/dev/serial/by-id/usb-...
       ./launch servobot_bridge robot.launch.xml robot:=a port:=/dev/ttyUSB0 -->
<launch>
  <arg name="robot" default="a" description="the robot this bridge drives: a or b"/>
  <arg name="port" default="/dev/ttyUSB0"
       description="serial device of the Stamp; prefer /dev/serial/by-id/..., which survives a replug"/>
  <arg name="params_file" default="$(find-pkg-share servobot_bridge)/config/bridge.yaml"
       description="parameters file of the bridge (baud, timeouts, real-time priority)"/>
  <arg name="team_topic" default="/best_team" description="servobot_msgs/Team topic to run"/>

  <group>
    <push-ros-namespace namespace="robot_$(var robot)"/>
    <node pkg="servobot_bridge" exec="stamp_bridge" name="stamp_bridge" output="screen"
          on_exit="shutdown">
      <param from="$(var params_file)"/>
      <param name="robot" value="$(var robot)"/>
      <param name="port" value="$(var port)"/>
      <remap from="team" to="$(var team_topic)"/>
    </node>
  </group>
</launch>
