cmake_minimum_required(VERSION 3.16)
project(servobot_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/Gene.msg"
  "msg/Chromosome.msg"
  "msg/Team.msg"
  "msg/GenerationStats.msg"
  "msg/GaitCommand.msg"
  "msg/RobotState.msg"
  "msg/ArenaState.msg"
  "msg/ActivationFrame.msg"
  "srv/RunTrial.srv"
  DEPENDENCIES std_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
