"""The virtual_lab node's plain parts, no rclpy: its command line and its checks, its parameters
(defaults, ranges, descriptions) and their checks, a PlaceLab request as Lab.place keywords, and
the values of the diagnostics it reports. lab_node.py wires them to ROS.
"""
import argparse
import math
import os

from servobot_bridge import protocol
from servobot_sim.units import to_metres, to_units

from . import leg_model

DEFAULTS = {'tracker_rate': 40.0, 'tracker_noise': 0.0, 'tracker_heading_noise': 0.0,
            'tracker_latency': 0.0, 'tracker_seed': 0, 'bumper_reach': 0.005}
# every parameter is read-only: (description, low, high); an integer default: an integer range
PARAMETERS = {
    'tracker_rate': ('Tracker poses per second and entity, Hz', 1.0, 200.0),
    'tracker_noise': ('Tracker position noise, sd in metres (0 = exact)', 0.0, 0.5),
    'tracker_heading_noise': ('Tracker heading noise, sd in radians (0 = exact)', 0.0, 1.0),
    'tracker_latency': ('Seconds from capture to publication (stamps stay the capture time)',
                        0.0, 5.0),
    'tracker_seed': ('Seed of the tracker noise', 0, 2 ** 31 - 1),
    'bumper_reach': ('The bumper closes this far (m) from a face of the box', 0.0, 0.05),
}


def check_parameters(value):
    """The parameters' values {name: value}, their types and ranges checked as the node uses
    them; ValueError names the parameter."""
    rate = value['tracker_rate']
    if not (isinstance(rate, float) and 1.0 <= rate <= 200.0):
        raise ValueError(f'tracker_rate = {rate!r} is out of range 1..200 Hz')
    reach = value['bumper_reach']
    if not (isinstance(reach, float) and 0.0 <= reach <= 0.05):
        raise ValueError(f'bumper_reach = {reach!r} is out of range 0..0.05 m')
    return value


def placement_from_request(request):
    """Lab.place keywords (arena units) from a PlaceLab request (metres); ValueError names the
    request's field."""
    out = {'robot_a': None, 'robot_b': None, 'box': None}
    for flag, field in (('set_robot_a', 'robot_a'), ('set_robot_b', 'robot_b'),
                        ('set_box', 'box')):
        if not getattr(request, flag):
            continue
        pose = getattr(request, field)
        for key in ('x', 'y', 'heading'):
            value = getattr(pose, key)
            if not math.isfinite(value):
                raise ValueError(f'{field}.{key} = {value!r} must be a finite number')
        out[field] = (to_units(pose.x), to_units(pose.y), pose.heading)
    return out


def diagnostic_values(snap, pulse_s, stamps, schedule_runs):
    """The key-values of the lab's diagnostic status, in order: the box (metres), the joint
    pushes, the pulse, the pairing of the Stamps' pulses, then each robot's pose, endurance,
    cycles, bumper and pushes, and for a robot on a serial link its schedule's bridge run (0:
    none yet) and its Stamp's counts. snap: Lab.snapshot(); stamps: {name: StampEmulator} of
    the robots on links; schedule_runs: {name: the bridge run its windows follow}."""
    values = {'box': f'{to_metres(snap["box"][0]):.4f} {to_metres(snap["box"][1]):.4f}',
              'joint_pushes': snap['joint_pushes'], 'pulse_s': pulse_s}
    holds = snap['holds']   # the serial path's pairing of the two Stamps' pulses
    values.update(holds_paired=holds['paired'], holds_alone=holds['alone'],
                  worst_pair_gap_ms=f'{holds["worst_pair_gap"] * 1e3:.1f}',
                  longest_hold_ms=f'{holds["longest"] * 1e3:.1f}')
    for name, r in snap['robots'].items():
        x, y, h = r['pose']
        values[f'robot_{name}_pose'] = f'{to_metres(x):.4f} {to_metres(y):.4f} {h:.4f}'
        for key in ('endurance', 'cycles', 'bumper', 'pushes'):
            values[f'robot_{name}_{key}'] = r[key]
        stamp = stamps.get(name)
        if stamp is not None:
            # the bridge run whose gait cycles its endurance windows follow (0: none yet)
            values[f'robot_{name}_schedule_run'] = schedule_runs.get(name, 0)
            counts = stamp.counts
            values[f'robot_{name}_frames'] = len(stamp.frames)
            values[f'robot_{name}_stamp_pulses'] = counts.get('pulses', 0)
            values[f'robot_{name}_stamp_timeouts'] = counts.get('timeouts', 0)
    return values


def build_parser():
    parser = argparse.ArgumentParser(
        prog='virtual_lab',
        description='The virtual ServoBot lab: the 2.5 x 2.5 m arena, the box and one or two '
                    'leg-model ServoBots, each behind an emulated BASIC Stamp on its own pty. '
                    'Publishes lab/robot_a/pose, lab/robot_b/pose, lab/box/pose (tracker view, '
                    'metres); services lab/reset, lab/place, lab/run_gaits; action '
                    'lab/run_team (servobot_msgs/RunTeam, in-process).')
    parser.add_argument('--link-a', help="keep robot a's Stamp behind a symlink at this path "
                        '(give it to stamp_bridge --port)')
    parser.add_argument('--link-b', help='likewise for robot b')
    parser.add_argument('--robots', default='a,b',
                        help='robots in the lab: a, b or a,b (default a,b); a robot without a '
                             'link moves only in lab/run_gaits')
    parser.add_argument('--baud', type=int, default=protocol.DEFAULT_BAUD,
                        help=f"the Stamps' line rate, 4800 or 9600 (default "
                             f'{protocol.DEFAULT_BAUD}); give the bridges the same')
    parser.add_argument('--model', help='robot model YAML (default: the shipped '
                        f'config/{leg_model.CONFIG_FILE})')
    return parser


def check_options(options):
    robots = tuple(r.strip() for r in options.robots.split(',') if r.strip())
    if not robots or len(set(robots)) != len(robots) or any(r not in 'ab' or len(r) != 1
                                                            for r in robots):
        raise ValueError(f'--robots = {options.robots!r} must be a, b or a,b')
    options.robots = robots
    protocol.check_baud(options.baud, '--baud')
    for name in ('a', 'b'):
        path = getattr(options, f'link_{name}')
        if path is None:
            continue
        if name not in robots:
            raise ValueError(f'--link-{name}: robot {name} is not in --robots {options.robots}')
        folder = os.path.dirname(os.path.abspath(path)) or '.'
        if not os.path.isdir(folder):
            raise ValueError(f'--link-{name} = {path!r}: folder {folder} does not exist')
        if os.path.exists(path) and not os.path.islink(path):
            raise ValueError(f'--link-{name} = {path!r} exists and is not a symlink; refusing '
                             'to replace it')
    if options.link_a and options.link_b and \
            os.path.abspath(options.link_a) == os.path.abspath(options.link_b):
        raise ValueError('--link-a and --link-b must be different paths')
    options.model_config = leg_model.load_model_config(options.model)
    return options
