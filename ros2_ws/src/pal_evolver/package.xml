<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>pal_evolver</name>
  <version>0.1.0</version>
  <description>Cyclic genetic algorithm, two-stage incremental learning, punctuated anytime learning and its baselines, and the evolve node.</description>
  <maintainer email="maintainers@servobot-pal.dev">servobot-pal maintainers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>python3-setuptools</buildtool_depend>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>servobot_msgs</exec_depend>
  <exec_depend>servobot_sim</exec_depend>
  <!-- the anytime experiment runs the lab's robots in-process -->
  <exec_depend>servobot_lab</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-numba</exec_depend>
  <!-- the XML launch files in launch/ -->
  <exec_depend>launch_ros</exec_depend>
  <exec_depend>launch_xml</exec_depend>
  <exec_depend>rviz2</exec_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-pytest-timeout</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
