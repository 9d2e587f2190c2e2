# servobot-pal on a Docker engine, as profiles (docker/README.md):
#   docker compose -f docker/compose.yaml --profile sim up      the evolver and the sim node
#   SERVOBOT_PORT_A=/dev/serial/by-id/usb-FTDI_...-if00-port0 \
#     docker compose -f docker/compose.yaml --profile robot up  a bridge per robot and deploy
# Host networking: the containers join the host's DDS graph, so `ros2 topic list`, RViz and
# Foxglove on the host see every topic. Topic names line up as in the launch files: the
# evolver publishes /best_team, the sim and the bridges run it; the profile robot is the graph
# of robots.launch.xml (bridges in /robot_a and /robot_b, deploy's /run_team reading the
# tracker on /tracker/robot_a/pose, /tracker/robot_b/pose, /tracker/box/pose).
name: servobot-pal

x-ros: &ros
  image: servobot-pal:latest
  build:
    context: ..
    dockerfile: docker/Dockerfile
  network_mode: host
  ipc: host   # Fast DDS shared memory between containers and with the host
  environment:
    ROS_DOMAIN_ID: "${ROS_DOMAIN_ID:-42}"
    ROS_AUTOMATIC_DISCOVERY_RANGE: "${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}"

x-bridge: &bridge
  <<: *ros
  profiles: [robot]
  # /dev/serial/by-id is bind-mounted (not a device mapped once at start), and the cgroup
  # rule lets the container open any USB serial adapter (major 188: ttyUSB; 166: ttyACM), so
  # a replugged adapter reappears inside. Nothing is needed at start: no /dev/ttyUSB0 either.
  volumes:
    - /dev/serial/by-id:/dev/serial/by-id:ro
  device_cgroup_rules:
    - "c 188:* rmw"
    - "c 166:* rmw"
  # the serial thread runs SCHED_FIFO (realtime_priority, default 10)
  cap_add: [SYS_NICE]
  ulimits:
    rtprio: 99

services:
  evolver:
    <<: *ros
    profiles: [sim]
    command: ["ros2", "run", "pal_evolver", "evolve", "--output", "/runs/latest"]
    volumes:
      - ./runs:/runs

  sim:
    <<: *ros
    profiles: [sim]
    command: ["ros2", "launch", "servobot_sim", "sim.launch.xml", "team_topic:=/best_team"]

  bridge_a:
    <<: *bridge
    command: ["ros2", "launch", "servobot_bridge", "robot.launch.xml", "robot:=a",
              "port:=${SERVOBOT_PORT_A:-/dev/serial/by-id/servobot-a}"]

  bridge_b:
    <<: *bridge
    command: ["ros2", "launch", "servobot_bridge", "robot.launch.xml", "robot:=b",
              "port:=${SERVOBOT_PORT_B:-/dev/serial/by-id/servobot-b}"]

  # team trials (RunTeam /run_team) on the two bridges above, measured by a camera tracker
  deploy:
    <<: *ros
    profiles: [robot]
    command: ["ros2", "launch", "servobot_bridge", "deploy.launch.xml",
              "robot_a_pose:=${SERVOBOT_POSE_A:-/tracker/robot_a/pose}",
              "robot_b_pose:=${SERVOBOT_POSE_B:-/tracker/robot_b/pose}",
              "box_pose:=${SERVOBOT_POSE_BOX:-/tracker/box/pose}"]
