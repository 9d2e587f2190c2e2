"""The names of the graph that several nodes (and the evolver's plain config) must agree on:
topics, services and actions. No rclpy: a plain module, so plain code can name an action too.
The QoS profiles and the node plumbing are ros_layer.py's.
"""
from servobot_sim import team_trial

FRAME = team_trial.FRAME                 # every pose and marker: the arena's frame, metres
ESTOP_TOPIC = '/estop'                   # std_msgs/Bool: true engages every bridge's e-stop
DIAGNOSTICS_TOPIC = '/diagnostics'
RUN_TEAM_ACTIONS = {'sim': 'sim/run_team', 'lab': 'lab/run_team', 'robots': 'run_team'}
GENERATION_STATS_TOPIC = 'generation_stats'
BEST_TEAM_TOPIC = 'best_team'


def bridge_name(robot, name):
    """A name in robot `robot`'s bridge namespace, e.g. bridge_name('a', 'gait_cycle')."""
    return f'robot_{robot}/{name}'


# a bridge's own names (relative: a bridge runs in its robot's namespace)
BRIDGE_GAIT_COMMAND = 'gait_command'
BRIDGE_GAIT_CYCLE = 'gait_cycle'
BRIDGE_BUMPER = 'bumper'
BRIDGE_START = 'start'
BRIDGE_STOP = 'stop'
# the lab's names
LAB_POSE_TOPICS = {'a': 'lab/robot_a/pose', 'b': 'lab/robot_b/pose', 'box': 'lab/box/pose'}
LAB_RESET = 'lab/reset'
LAB_PLACE = 'lab/place'
LAB_RUN_GAITS = 'lab/run_gaits'
# where deploy (and calibrate on hardware) read a camera tracker, remapped to the lab's
TRACKER_POSE_TOPICS = {'a': 'tracker/robot_a/pose', 'b': 'tracker/robot_b/pose',
                       'box': 'tracker/box/pose'}
