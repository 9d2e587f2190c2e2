"""servobot_inspect: list, echo, record (rosbag2 MCAP) and play topics without a ROS install."""
