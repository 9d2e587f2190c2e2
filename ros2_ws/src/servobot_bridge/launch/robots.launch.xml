<?xml version="1.0"?>
<!-- Team trials on two real ServoBots: a stamp_bridge per robot on its /dev/serial/by-id port
     (namespaces robot_a and robot_b, as robot.launch.xml starts them) and deploy serving the
     RunTeam action /run_team, reading a camera tracker. The tracker must publish
     geometry_msgs/PoseStamped in metres, frame arena (origin at the corner the robots start in,
     x along robot A's start heading), stamped with the capture time; remap its names here.
       ros2 launch servobot_bridge robots.launch.xml port_a:=/dev/serial/by-id/usb-..._A-if00-port0
           port_b:=/dev/serial/by-id/usb-..._B-if00-port0 robot_a_pose:=/camera/tag_1/pose
     The docker compose profile `robot` starts this same graph (bridge_a, bridge_b, deploy). -->
<launch>
  <arg name="port_a" default="/dev/serial/by-id/servobot-a"
       description="robot a's serial device; prefer /dev/serial/by-id/..., which survives a replug"/>
  <arg name="port_b" default="/dev/serial/by-id/servobot-b" description="robot b's serial device"/>
  <arg name="params_file" default="$(find-pkg-share servobot_bridge)/config/bridge.yaml"
       description="parameters file of both bridges (baud, timeouts, real-time priority)"/>
  <arg name="deploy_params" default="$(find-pkg-share servobot_bridge)/config/deploy.yaml"
       description="parameters file of deploy (timeouts, tolerances, prediction model)"/>
  <arg name="team_topic" default="/best_team" description="servobot_msgs/Team topic the bridges arm"/>
  <arg name="robot_a_pose" default="/tracker/robot_a/pose" description="tracker topic of robot a"/>
  <arg name="robot_b_pose" default="/tracker/robot_b/pose" description="tracker topic of robot b"/>
  <arg name="box_pose" default="/tracker/box/pose" description="tracker topic of the box"/>

  <group>
    <push-ros-namespace namespace="robot_a"/>
    <node pkg="servobot_bridge" exec="stamp_bridge" name="stamp_bridge" output="screen"
          on_exit="shutdown">
      <param from="$(var params_file)"/>
      <param name="robot" value="a"/>
      <param name="port" value="$(var port_a)"/>
      <remap from="team" to="$(var team_topic)"/>
    </node>
  </group>
  <group>
    <push-ros-namespace namespace="robot_b"/>
    <node pkg="servobot_bridge" exec="stamp_bridge" name="stamp_bridge" output="screen"
          on_exit="shutdown">
      <param from="$(var params_file)"/>
      <param name="robot" value="b"/>
      <param name="port" value="$(var port_b)"/>
      <remap from="team" to="$(var team_topic)"/>
    </node>
  </group>
  <node pkg="servobot_bridge" exec="deploy" name="deploy" output="screen" on_exit="shutdown">
    <param from="$(var deploy_params)"/>
    <param name="placement" value="wait"/>
    <remap from="tracker/robot_a/pose" to="$(var robot_a_pose)"/>
    <remap from="tracker/robot_b/pose" to="$(var robot_b_pose)"/>
    <remap from="tracker/box/pose" to="$(var box_pose)"/>
  </node>
</launch>
