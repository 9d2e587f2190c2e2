<?xml version="1.0"?>
<!-- The whole virtual lab graph for team trials, one command: virtual_lab (two leg-model
     ServoBots behind emulated Stamps on ptys, a tracker), a stamp_bridge per robot on its pty
     (namespaces robot_a and robot_b), and deploy serving the RunTeam action /run_team on them
     over the serial path, with the lab's tracker topics and lab/place for the start poses.
       ros2 launch servobot_lab lab_team.launch.xml                     (full install)
       ./launch servobot_lab lab_team.launch.xml                        (pip path)
     The pty links default to one pair per ROS_DOMAIN_ID, so two labs on one machine do not
     clash. In-process, faster than real time and without serial links: /lab/run_team. -->
<launch>
  <arg name="link_a" default="/tmp/servobot-lab-$(env ROS_DOMAIN_ID 0)-a"
       description="symlink to robot a's emulated Stamp (the bridge's port)"/>
  <arg name="link_b" default="/tmp/servobot-lab-$(env ROS_DOMAIN_ID 0)-b"
       description="symlink to robot b's emulated Stamp"/>
  <arg name="baud" default="9600" description="line rate of the Stamps and bridges: 4800 or 9600"/>
  <arg name="bridge_params" default="$(find-pkg-share servobot_bridge)/config/bridge.yaml"
       description="parameters file of both bridges"/>
  <arg name="deploy_params" default="$(find-pkg-share servobot_bridge)/config/deploy.yaml"
       description="parameters file of deploy (timeouts, tolerances, prediction model)"/>
  <arg name="tracker_timeout" default="1.0"
       description="s a tracker pose may age before a trial ends (a loaded host delays the lab's)"/>

  <!-- on_exit="shutdown" on every node: the graph runs whole or not at all -->
  <node pkg="servobot_lab" exec="virtual_lab" name="virtual_lab" output="screen"
        on_exit="shutdown" args="--link-a $(var link_a) --link-b $(var link_b) --baud $(var baud)"/>
  <group>
    <push-ros-namespace namespace="robot_a"/>
    <node pkg="servobot_bridge" exec="stamp_bridge" name="stamp_bridge" output="screen"
          on_exit="shutdown">
      <param from="$(var bridge_params)"/>
      <param name="robot" value="a"/>
      <param name="port" value="$(var link_a)"/>
      <param name="baud" value="$(var baud)"/>
    </node>
  </group>
  <group>
    <push-ros-namespace namespace="robot_b"/>
    <node pkg="servobot_bridge" exec="stamp_bridge" name="stamp_bridge" output="screen"
          on_exit="shutdown">
      <param from="$(var bridge_params)"/>
      <param name="robot" value="b"/>
      <param name="port" value="$(var link_b)"/>
      <param name="baud" value="$(var baud)"/>
    </node>
  </group>
  <node pkg="servobot_bridge" exec="deploy" name="deploy" output="screen" on_exit="shutdown">
    <param from="$(var deploy_params)"/>
    <param name="placement" value="lab"/>
    <param name="tracker_timeout" value="$(var tracker_timeout)"/>
    <remap from="tracker/robot_a/pose" to="lab/robot_a/pose"/>
    <remap from="tracker/robot_b/pose" to="lab/robot_b/pose"/>
    <remap from="tracker/box/pose" to="lab/box/pose"/>
  </node>
</launch>
