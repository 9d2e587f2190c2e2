# The sim node, the evolver and the serial bridge, each in its own container on one DDS domain.
#   SERVOBOT_SERIAL=/dev/ttyUSB0 docker compose -f docker/compose.yaml up
name: servobot-pal

x-ros: &ros
  image: servobot-pal:latest
  build:
    context: ..
    dockerfile: docker/Dockerfile
  environment:
    ROS_DOMAIN_ID: "${ROS_DOMAIN_ID:-42}"
    ROS_AUTOMATIC_DISCOVERY_RANGE: SUBNET
  networks: [ros]
  ipc: shareable

services:
  sim:
    <<: *ros
    command: ["ros2", "run", "servobot_sim", "sim"]

  evolver:
    <<: *ros
    command: ["ros2", "run", "pal_evolver", "evolve", "--output", "/runs/latest"]
    volumes:
      - ./runs:/runs

  bridge:
    <<: *ros
    command: ["ros2", "run", "servobot_bridge", "stamp_bridge", "--port", "/dev/servobot", "--robot", "a"]
    devices:
      - "${SERVOBOT_SERIAL:-/dev/ttyUSB0}:/dev/servobot"

networks:
  ros: {}
