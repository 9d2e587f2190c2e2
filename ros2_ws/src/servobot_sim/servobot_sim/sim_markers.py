"""What the sim node publishes, built from a model snapshot (messages only, no rclpy): the
ArenaState and RobotState in arena units, and the poses and RViz markers in metres (REP 103).

Every function takes the stamp to write, so that one tick's messages carry one time.
"""
import math

from geometry_msgs.msg import Point
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

from servobot_msgs.msg import ArenaState, RobotState
from servobot_sim import genes, team_trial
from servobot_sim.units import to_metres

FRAME = team_trial.FRAME
ROBOT_IDS = {'a': 0, 'b': 1}   # RobotState.robot


def colour(r, g, b, a=1.0):
    return ColorRGBA(r=float(r), g=float(g), b=float(b), a=float(a))


ROBOT_COLOURS = {'a': colour(0.12, 0.37, 0.75), 'b': colour(0.78, 0.22, 0.12)}
BOX_COLOUR = colour(0.55, 0.43, 0.25, 0.9)


def arena_state(snapshot, stamp):
    """servobot_msgs/ArenaState of a model snapshot (units, radians)."""
    msg = ArenaState()
    msg.header.frame_id = FRAME
    msg.header.stamp = stamp
    msg.step = snapshot.step
    msg.stage = snapshot.stage
    msg.robot_a = robot_state(snapshot, 'a', stamp)
    msg.robot_b = robot_state(snapshot, 'b', stamp)
    msg.box_x = float(snapshot.box_x)
    msg.box_y = float(snapshot.box_y)
    msg.finished = bool(snapshot.finished)
    msg.fitness = float(snapshot.fitness)
    return msg


def robot_state(snapshot, name, stamp):
    """servobot_msgs/RobotState of robot `name` ('a' or 'b') in a model snapshot."""
    robot = snapshot.robots[name]
    msg = RobotState()
    msg.header.frame_id = FRAME
    msg.header.stamp = stamp
    msg.step = snapshot.step if robot.present else 0
    msg.robot = ROBOT_IDS[name]
    msg.present = bool(robot.present)
    msg.x, msg.y, msg.heading = float(robot.x), float(robot.y), float(robot.heading)
    msg.endurance = min(int(robot.endurance), 255)
    msg.cycle = int(robot.cycle)
    msg.gene = int(robot.gene)
    msg.repetition = int(robot.repetition)
    msg.turn = genes.gait_turn(robot.gait)
    msg.speed = genes.gait_speed(robot.gait)
    msg.box_contact = bool(robot.box_contact)
    return msg


def poses(snapshot, stamp):
    """{'a', 'b' (present robots only), 'box'}: geometry_msgs/PoseStamped in metres."""
    found = {name: team_trial.pose_msg((robot.x, robot.y, robot.heading), stamp)
             for name, robot in snapshot.robots.items() if robot.present}
    found['box'] = team_trial.pose_msg((snapshot.box_x, snapshot.box_y, 0.0), stamp)
    return found


def markers(snapshot, config, box_path, stamp):
    """The arena as a MarkerArray, in metres (REP 103): the outline, the box's start, the box
    and its path so far (`box_path`, [(x, y)] in units), each robot and its heading. Every
    length below is in units, converted once where it is written into a message."""

    def point(x, y, z=0.0):
        return Point(x=float(to_metres(x)), y=float(to_metres(y)), z=float(to_metres(z)))

    size, box = config.arena_size, config.box_size
    found = []

    def marker(ns, kind, rgba, **scale):
        m = Marker()
        m.header.frame_id = FRAME
        m.header.stamp = stamp
        m.ns, m.id, m.type, m.action = ns, 0, kind, Marker.ADD
        m.pose.orientation.w = 1.0
        m.scale.x = float(to_metres(scale.get('x', 1.0)))
        m.scale.y = float(to_metres(scale.get('y', 1.0)))
        m.scale.z = float(to_metres(scale.get('z', 1.0)))
        m.color = rgba
        found.append(m)
        return m

    outline = marker('arena', Marker.LINE_STRIP, colour(0.1, 0.1, 0.1), x=1.0)
    outline.points = [point(x, y) for x, y in
                      ((0, 0), (size, 0), (size, size), (0, size), (0, 0))]
    x0, y0 = config.box_start
    h = box / 2.0
    start = marker('box_start', Marker.LINE_STRIP, colour(0.55, 0.43, 0.25, 0.6), x=0.5)
    start.points = [point(x, y) for x, y in
                    ((x0 - h, y0 - h), (x0 + h, y0 - h), (x0 + h, y0 + h),
                     (x0 - h, y0 + h), (x0 - h, y0 - h))]
    cube = marker('box', Marker.CUBE, BOX_COLOUR, x=box, y=box, z=box / 2.0)
    cube.pose.position = point(snapshot.box_x, snapshot.box_y, box / 4.0)
    path = marker('box_path', Marker.LINE_STRIP, colour(0.55, 0.43, 0.25), x=0.8)
    points = box_path if len(box_path) > 1 else box_path * 2
    path.points = [point(x, y, 0.1) for x, y in points]
    diameter = config.robot_diameter
    for name, robot in snapshot.robots.items():
        body = marker(f'robot_{name}', Marker.CYLINDER, ROBOT_COLOURS[name], x=diameter,
                      y=diameter, z=diameter / 2.0)
        arrow = marker(f'robot_{name}_heading', Marker.ARROW, colour(0.05, 0.05, 0.05),
                       x=0.6, y=1.2, z=1.2)
        if not robot.present:
            body.action = arrow.action = Marker.DELETE
            continue
        body.pose.position = point(robot.x, robot.y, diameter / 4.0)
        reach = 1.5 * diameter
        arrow.points = [
            point(robot.x, robot.y, diameter / 2.0),
            point(robot.x + reach * math.cos(robot.heading),
                  robot.y + reach * math.sin(robot.heading), diameter / 2.0)]
    return MarkerArray(markers=found)
