rosbag2_bagfile_information:
  version: 9
  storage_identifier: mcap
  duration:
    nanoseconds: 451429133
  starting_time:
    nanoseconds_since_epoch: 1797929382080852934
  message_count: 32
  topics_with_message_count:
  - topic_metadata:
      name: /arena_state
      type: servobot_msgs/msg/ArenaState
      serialization_format: cdr
      offered_qos_profiles:
      - history: unknown
        depth: 0
        reliability: reliable
        durability: volatile
        deadline:
          sec: 9223372036
          nsec: 854775807
        lifespan:
          sec: 9223372036
          nsec: 854775807
        liveliness: automatic
        liveliness_lease_duration:
          sec: 9223372036
          nsec: 854775807
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_a676f7a5b83ec62c09bda8950ee19e54d628b1b59e54ea3437f8cb055d1bd200
    message_count: 10
  - topic_metadata:
      name: /elite_team
      type: servobot_msgs/msg/Team
      serialization_format: cdr
      offered_qos_profiles:
      - history: unknown
        depth: 0
        reliability: reliable
        durability: transient_local
        deadline:
          sec: 9223372036
          nsec: 854775807
        lifespan:
          sec: 9223372036
          nsec: 854775807
        liveliness: automatic
        liveliness_lease_duration:
          sec: 9223372036
          nsec: 854775807
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_7903c503ffa759bdcc2f08b6ae8aece41300924d46a45b0a9fbdca2f42384033
    message_count: 2
  - topic_metadata:
      name: /generation_stats
      type: servobot_msgs/msg/GenerationStats
      serialization_format: cdr
      offered_qos_profiles:
      - history: unknown
        depth: 0
        reliability: reliable
        durability: volatile
        deadline:
          sec: 9223372036
          nsec: 854775807
        lifespan:
          sec: 9223372036
          nsec: 854775807
        liveliness: automatic
        liveliness_lease_duration:
          sec: 9223372036
          nsec: 854775807
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_67387a85131f5ef012f62e1234b2f47b39fbd086043fa76a276a93a88d7238d4
    message_count: 10
  - topic_metadata:
      name: /robot_a/pose
      type: geometry_msgs/msg/PoseStamped
      serialization_format: cdr
      offered_qos_profiles:
      - history: unknown
        depth: 0
        reliability: best_effort
        durability: volatile
        deadline:
          sec: 9223372036
          nsec: 854775807
        lifespan:
          sec: 9223372036
          nsec: 854775807
        liveliness: automatic
        liveliness_lease_duration:
          sec: 9223372036
          nsec: 854775807
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_10f3786d7d40fd2b54367835614bff85d4ad3b5dab62bf8bca0cc232d73b4cd8
    message_count: 10
  compression_format: ''
  compression_mode: ''
  relative_file_paths:
  - before_speed_0.mcap
  files:
  - path: before_speed_0.mcap
    starting_time:
      nanoseconds_since_epoch: 1797929382080852934
    duration:
      nanoseconds: 451429133
    message_count: 32
  custom_data:
    recorder: servobot_inspect record
  ros_distro: kilted
