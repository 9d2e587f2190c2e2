# servobot-pal on a full ROS 2 Kilted install: ros2 run, ros2 topic, ros2 bag all available.
#   docker build -f docker/Dockerfile -t servobot-pal .
#   docker run --rm -it servobot-pal ros2 run pal_evolver evolve --help
FROM ros:kilted-ros-base

SHELL ["/bin/bash", "-o", "pipefail", "-c"]
ENV DEBIAN_FRONTEND=noninteractive

# The bag tools and MCAP storage that the pip path has to do without.
RUN apt-get update \
    && apt-get install -y --no-install-recommends \
       python3-pip \
       ros-kilted-rosbag2 \
       ros-kilted-rosbag2-storage-mcap \
    && rm -rf /var/lib/apt/lists/*

WORKDIR /ws
COPY ros2_ws/src ./src

# rosdep resolves each package.xml's dependencies to Ubuntu/ROS packages.
RUN apt-get update \
    && rosdep update --rosdistro kilted \
    && rosdep install --from-paths src --ignore-src -y --rosdistro kilted \
    && rm -rf /var/lib/apt/lists/*

RUN . /opt/ros/kilted/setup.bash \
    && colcon build --event-handlers console_direct- \
    && rm -rf build log

COPY docker/entrypoint.sh /entrypoint.sh
ENTRYPOINT ["/entrypoint.sh"]
CMD ["ros2", "run", "pal_evolver", "evolve"]
