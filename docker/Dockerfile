# servobot-pal on a full ROS 2 Kilted install (Ubuntu noble): ros2 run, ros2 launch, ros2 bag.
#   docker build -f docker/Dockerfile -t servobot-pal .
#   docker compose -f docker/compose.yaml --profile sim up      (docker/README.md)
FROM ros:kilted-ros-base

SHELL ["/bin/bash", "-o", "pipefail", "-c"]
# rosdep's pip keys (python3-rosbags-pip) install into the system Python, which noble's pip
# refuses (PEP 668, externally managed) unless told otherwise.
ENV DEBIAN_FRONTEND=noninteractive \
    PIP_BREAK_SYSTEM_PACKAGES=1 \
    PIP_NO_CACHE_DIR=1

# The bag tools and MCAP storage that the pip path has to do without.
RUN apt-get update \
    && apt-get install -y --no-install-recommends \
       python3-pip \
       ros-kilted-rosbag2 \
       ros-kilted-rosbag2-storage-mcap \
    && rm -rf /var/lib/apt/lists/*

WORKDIR /ws
# Dependencies from the package.xml files alone, so that a source change does not re-run
# rosdep (nor invalidate this layer).
COPY ros2_ws/src/servobot_msgs/package.xml src/servobot_msgs/
COPY ros2_ws/src/servobot_sim/package.xml src/servobot_sim/
COPY ros2_ws/src/pal_evolver/package.xml src/pal_evolver/
COPY ros2_ws/src/servobot_bridge/package.xml src/servobot_bridge/
COPY ros2_ws/src/servobot_lab/package.xml src/servobot_lab/
COPY ros2_ws/src/servobot_inspect/package.xml src/servobot_inspect/
COPY requirements.txt /tmp/requirements.txt
# Skipped keys: python3-numba has no apt package on noble (ros2_ws/rosdep_keys.yaml), so numba
# and llvmlite come from pip at requirements.txt's pins (they accept noble's numpy 1.26);
# rviz2 is a desktop tool: this image is headless, and host networking lets the host's RViz
# see the graph.
RUN apt-get update \
    && rosdep update --rosdistro kilted \
    && rosdep install --from-paths src --ignore-src -y --rosdistro kilted \
       --skip-keys "python3-numba rviz2" \
    && grep -E '^(numba|llvmlite)==' /tmp/requirements.txt > /tmp/numba.txt \
    && pip3 install --no-cache-dir --no-deps -r /tmp/numba.txt \
    && rm -rf /var/lib/apt/lists/* /tmp/numba.txt

COPY ros2_ws/src ./src
RUN . /opt/ros/kilted/setup.bash \
    && colcon build --event-handlers console_direct- \
    && rm -rf build log

COPY docker/entrypoint.sh /entrypoint.sh
ENTRYPOINT ["/entrypoint.sh"]
CMD ["ros2", "launch", "pal_evolver", "evolve_watch.launch.xml"]
