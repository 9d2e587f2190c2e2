<?xml version="1.0"?>
<!-- deploy alone, for bridges started elsewhere (robot.launch.xml robot:=a and robot:=b, or
     the compose profile `robot`): the RunTeam action /run_team on the bridges in namespaces
     robot_a and robot_b, and a camera tracker's topics (PoseStamped, metres, frame arena).
       ros2 launch servobot_bridge deploy.launch.xml robot_a_pose:=/camera/tag_1/pose -->
<launch>
  <arg name="deploy_params" default="$(find-pkg-share servobot_bridge)/config/deploy.yaml"
       description="parameters file of deploy (timeouts, tolerances, prediction model)"/>
  <arg name="placement" default="wait"
       description="start poses: wait (hardware: prompt and wait for the tracker) or lab (lab/place)"/>
  <arg name="robot_a_pose" default="/tracker/robot_a/pose" description="tracker topic of robot a"/>
  <arg name="robot_b_pose" default="/tracker/robot_b/pose" description="tracker topic of robot b"/>
  <arg name="box_pose" default="/tracker/box/pose" description="tracker topic of the box"/>

  <node pkg="servobot_bridge" exec="deploy" name="deploy" output="screen" on_exit="shutdown">
    <param from="$(var deploy_params)"/>
    <param name="placement" value="$(var placement)"/>
    <remap from="tracker/robot_a/pose" to="$(var robot_a_pose)"/>
    <remap from="tracker/robot_b/pose" to="$(var robot_b_pose)"/>
    <remap from="tracker/box/pose" to="$(var box_pose)"/>
  </node>
</launch>
