<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>servobot_inspect</name>
  <version>0.1.0</version>
  <description>Inspection without a ROS install: list topics, echo them as YAML, record them to a rosbag2 (MCAP) bag that survives kill -9, and play a bag back.</description>
  <maintainer email="maintainers@servobot-pal.dev">servobot-pal maintainers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>python3-setuptools</buildtool_depend>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <!-- pip keys (rosdep installs them with pip); the versions are pinned in requirements.txt.
       `inspect serve` needs foxglove-sdk, which has no key: pip install foxglove-sdk. -->
  <exec_depend>python3-rosbags-pip</exec_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-pytest-timeout</test_depend>
  <test_depend>mcap-ros2-support</test_depend>
  <test_depend>python3-websockets</test_depend>
  <test_depend>std_msgs</test_depend>
  <test_depend>geometry_msgs</test_depend>
  <test_depend>std_srvs</test_depend>
  <test_depend>servobot_msgs</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
