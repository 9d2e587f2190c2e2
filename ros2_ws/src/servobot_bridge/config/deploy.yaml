# Parameters of deploy (team trials on two robots behind stamp_bridges), the file that
# lab_team.launch.xml, robots.launch.xml and deploy.launch.xml pass. Copy and edit, then:
#   ros2 launch servobot_bridge robots.launch.xml deploy_params:=/path/to/my_deploy.yaml ...
# Doubles must be written with a decimal point (2.0, not 2): ROS parameters are typed.
/**/deploy:
  ros__parameters:
    tracker_timeout: 0.5      # s: a tracker pose older than this (message age) ends a trial
    link_timeout: 1.5         # s past a gait cycle's schedule with no report of it: link_lost
    start_delay: 1.0          # s from the start calls to the shared start time
    settle_time: 0.3          # s after the end: the box pose the fitness is measured on
    position_tolerance: 0.03  # m: start poses, robots and box
    heading_tolerance: 0.17   # rad (~10 deg): start poses, robots
    placement_timeout: 0.0    # s to wait for the start poses; 0 = until cancelled
    gait_table: ''            # predicted fitness: '' = the default table, a name or a YAML file
    arena: ''                 # predicted fitness: '' = the default arena, a preset or a YAML file
