# Defaults of the sim node (ros2 run servobot_sim sim), the same values it declares itself;
# a test holds the two equal. Copy and edit, then:
#   ros2 run servobot_sim sim --ros-args --params-file my_sim.yaml
# Doubles must be written with a decimal point (10.0, not 10): ROS parameters are typed.
servobot_sim:
  ros__parameters:
    rate: 1.0                 # multiple of real time (one gait cycle = 29 x 25 ms), 0.01..1000
    command_timeout: 25.0     # s after a GaitCommand arrives when its robot stands; 0 = never
    gait_table: ''            # robot A's (and B's) gait table: ideal, servobot or a YAML file;
                              # empty = the default table (servobot)
    gait_table_b: ''          # robot B's gait table; empty = the same as gait_table
    arena: ''                 # model options: a preset (classic, paper) or an arena YAML
                              # file; empty = the default arena (paper)
    stage: 2                  # gait-command trials: 2 = both robots, 1 = solo_robot alone
    solo_robot: a             # the robot present in stage-1 gait-command trials: a or b
    arena_size: 250.0         # units (~1 cm)
    box_size: 18.0
    box_start: [125.0, 125.0]
    robot_diameter: 6.0
    robot_a_start: [10.0, 5.0, 0.0]    # x, y, heading in degrees counter-clockwise from +x
    robot_b_start: [5.0, 10.0, 90.0]
    max_steps: 200            # gait cycles per trial, 1..100000
    team_topic: team          # read-only; e.g. best_team to follow the evolver
