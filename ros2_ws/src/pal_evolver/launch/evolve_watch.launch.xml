<?xml version="1.0"?>
<!-- The evolver, and the sim node running the evolver's best team as it improves: the sim's
     `team` topic is remapped onto the evolver's latched /best_team. When the run ends (or stops
     on an error) the sim stops too.
       ros2 launch pal_evolver evolve_watch.launch.xml rviz:=true      (full install)
       ./launch pal_evolver evolve_watch.launch.xml seed:=3            (pip path) -->
<launch>
  <arg name="seed" default="1" description="random seed of the run"/>
  <arg name="scheme" default="pal" description="partner scheme: pal, pal-sampled, cca, single, random"/>
  <arg name="rate" default="4.0" description="sim speed, multiple of real time (a double)"/>
  <arg name="rviz" default="false" description="also start RViz with the arena view (full install)"/>

  <node pkg="pal_evolver" exec="evolve" name="evolve" output="screen" on_exit="shutdown">
    <param name="seed" value="$(var seed)"/>
    <param name="scheme" value="$(var scheme)"/>
  </node>
  <node pkg="servobot_sim" exec="sim" name="servobot_sim" output="screen" on_exit="shutdown">
    <param from="$(find-pkg-share servobot_sim)/config/sim.yaml"/>
    <param name="rate" value="$(var rate)"/>
    <remap from="team" to="/best_team"/>
  </node>
  <node pkg="rviz2" exec="rviz2" name="rviz2" if="$(var rviz)"
        args="-d $(find-pkg-share servobot_sim)/rviz/arena.rviz"/>
</launch>
