<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>servobot_inspect</name>
  <version>0.1.0</version>
  <description>Inspection without a ROS install: list topics, echo them as YAML, record them to a rosbag2 (MCAP) bag that survives kill -9, and play a bag back.</description>
  <maintainer email="maintainers@servobot-pal.dev">servobot-pal maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>servobot_msgs</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <!-- rosbags (and, for the tests, mcap + mcap-ros2-support) have no rosdep key: they come
       from pip, pinned in the top-level requirements.txt. -->
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
