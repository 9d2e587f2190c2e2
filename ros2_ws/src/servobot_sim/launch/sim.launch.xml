<?xml version="1.0"?>
<!-- The sim node: the paper's arena in real time (or `rate` times faster), optionally with RViz.
       ros2 launch servobot_sim sim.launch.xml rate:=4.0 rviz:=true    (full install)
       ./launch servobot_sim sim.launch.xml rate:=4.0                  (pip path)
     Run the evolver's best team: team_topic:=/best_team. -->
<launch>
  <arg name="rate" default="1.0"
       description="speed as a multiple of real time, 0.01..1000 (a double: write 4.0, not 4)"/>
  <arg name="team_topic" default="team"
       description="servobot_msgs/Team topic the sim runs, e.g. /best_team (the evolver's)"/>
  <arg name="params_file" default="$(find-pkg-share servobot_sim)/config/sim.yaml"
       description="parameters file of the sim node (arena, gait table, stage...)"/>
  <arg name="rviz" default="false" description="also start RViz with the arena view (full install)"/>

  <node pkg="servobot_sim" exec="sim" name="servobot_sim" output="screen" on_exit="shutdown">
    <param from="$(var params_file)"/>
    <param name="rate" value="$(var rate)"/>
    <remap from="team" to="$(var team_topic)"/>
  </node>
  <node pkg="rviz2" exec="rviz2" name="rviz2" if="$(var rviz)"
        args="-d $(find-pkg-share servobot_sim)/rviz/arena.rviz"/>
</launch>
