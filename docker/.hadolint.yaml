# ROS apt packages track the ros:kilted image's own snapshot; pinning their versions here would
# break on every sync of the ROS apt repository.
ignored:
  - DL3008
