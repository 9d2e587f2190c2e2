#!/bin/bash
# Source ROS 2 and the workspace overlay, then run the command.
set -e
# shellcheck disable=SC1091
source /opt/ros/kilted/setup.bash
# shellcheck disable=SC1091
source /ws/install/setup.bash
exec "$@"
