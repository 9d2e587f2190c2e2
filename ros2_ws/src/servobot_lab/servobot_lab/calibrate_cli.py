"""The `calibrate` command: its command line, its checks, and the mode it runs. --in-process
measures a virtual lab robot here, with no ROS graph (calibrate.py's logic on the in-process
lab); every other mode runs over ROS (calibrate_node.py: a stamp_bridge and a tracker or a tape
measure, or the lab's services). Exit codes: 0, 2 for a bad option or a failed measurement (one
line on stderr), 130 when interrupted (the progress is kept for a resume).
"""
import argparse
import math
import os
import sys

from servobot_sim import gait_tables, genes
from servobot_sim.units import to_metres, to_units

from .calibrate import (
    CYCLES,
    FORMS,
    LAB_START,
    REPETITIONS,
    TRANSITION_DESIGNS,
    TRANSITION_NODES,
    check_counts,
    check_gaits,
    lab_source,
    measure,
    speed_codes,
)


def _parse_range(text):
    out = []
    for part in str(text).split(','):
        part = part.strip()
        if not part:
            continue
        if '..' in part:
            lo, hi = part.split('..', 1)
            out.extend(range(int(lo), int(hi) + 1))
        else:
            out.append(int(part))
    return out


def build_parser():
    parser = argparse.ArgumentParser(
        prog='calibrate',
        description='Measure every gait (0..31) of a ServoBot and write the gait table '
                    'servobot_sim loads. Through a running stamp_bridge, with the pose from a '
                    'tracker topic (--pose-topic) or from a tape measure (--manual); in the '
                    'virtual lab also through its in-process service (--fast) or with no ROS '
                    'at all (--in-process).')
    parser.add_argument('--robot', default='a', choices=('a', 'b'), help='robot (default a)')
    parser.add_argument('-o', '--output', help='gait table YAML to write (default: '
                        'gait_table_robot_<robot>.yaml in the current folder)')
    parser.add_argument('--gaits', default='0..31',
                        help='gaits to measure, e.g. 0..31 (default) or 1,16,31; a table is '
                             'written only when all of 1..31 were measured')
    parser.add_argument('--speeds', default='0',
                        help=f'speed levels to measure every gait at: 0 (default) or '
                             f'0..{genes.SPEED_MAX} (the speed axis of the table, about 2.5 '
                             'times the robot time of form paper)')
    parser.add_argument('--repetitions', type=int, default=REPETITIONS,
                        help=f'runs per gait, each from rest (default {REPETITIONS})')
    parser.add_argument('--cycles', type=int, default=CYCLES,
                        help=f'gait cycles per run, the first dropped (default {CYCLES})')
    parser.add_argument('--form', default='full', choices=FORMS,
                        help='full (default): every term of the table, the lateral drift, the '
                             "first cycle from rest and the transitions; paper: the paper's two "
                             'columns (distance, turn) and their spread')
    parser.add_argument('--transitions', default='nodes', choices=TRANSITION_DESIGNS,
                        help='first cycles after another gait (form full): nodes (default: '
                             'after gaits ' + ','.join(map(str, TRANSITION_NODES)) + ' and '
                             'interpolated between them), pairs (after every gait, about 2.5 '
                             'times the robot time), none')
    mode = parser.add_mutually_exclusive_group()
    mode.add_argument('--in-process', action='store_true',
                      help='calibrate a virtual lab robot in this process (no ROS graph)')
    mode.add_argument('--fast', action='store_true',
                      help="through a running virtual_lab's lab/run_gaits service, faster than "
                           'real time (no bridge)')
    mode.add_argument('--manual', action='store_true',
                      help="no tracker: type the robot's pose (cm, degrees) at prompts")
    parser.add_argument('--pose-topic', help='tracker topic (geometry_msgs/PoseStamped, metres, '
                        'best-effort; default lab/robot_<robot>/pose)')
    parser.add_argument('--lab', action='store_true',
                        help="put the robot back through the virtual lab's lab/place service "
                             'before every run, instead of asking')
    parser.add_argument('--start', default=None, metavar='X,Y,HEADING',
                        help='lab start pose in metres and degrees (default 0.6,0.6,0)')
    parser.add_argument('--gait-topic',
                        help="the bridge's GaitCommand topic (default gait_command)")
    parser.add_argument('--frame-topic',
                        help="the bridge's ActivationFrame topic (default activation_frame)")
    parser.add_argument('--check', metavar='TABLE',
                        help='a drift check: measure --gaits (e.g. 1,16,31) and compare them '
                             'with this gait table (name or file) instead of writing one; exit '
                             '1 if a gait drifted more than 3 standard errors')
    parser.add_argument('--restart', action='store_true',
                        help='discard the saved progress of an interrupted calibration '
                             '(OUTPUT.partial.yaml) instead of resuming it')
    parser.add_argument('--timeout', type=float,
                        help='seconds to wait for the bridge, the tracker or a service '
                             '(default 30)')
    return parser


def check_options(options):
    """Validated (gaits, start) from parsed options, the gaits as codes at every --speeds
    level (calibrate.speed_codes); ValueError names the option."""
    try:
        turns = [genes.check_turn(t, '--gaits') for t in _parse_range(options.gaits)]
        gaits = check_gaits(turns, '--gaits')
    except ValueError as exc:
        if 'invalid literal' in str(exc):
            raise ValueError(f'--gaits = {options.gaits!r} must be indices 0..31 like 0..31 or '
                             '1,16,31') from None
        raise
    try:
        speeds = [genes.check_speed(s, '--speeds') for s in _parse_range(options.speeds)]
    except ValueError as exc:
        if 'invalid literal' in str(exc):
            raise ValueError(f'--speeds = {options.speeds!r} must be speed levels like 0 or '
                             f'0..{genes.SPEED_MAX}') from None
        raise
    if not speeds or len(set(speeds)) != len(speeds):
        raise ValueError(f'--speeds = {options.speeds!r} must list distinct speed levels '
                         f'0..{genes.SPEED_MAX}')
    gaits = speed_codes(gaits, sorted(speeds))
    if options.check is not None:
        try:
            table = gait_tables.load_gait_table(options.check)
        except (OSError, ValueError) as exc:
            raise ValueError(f'--check = {options.check!r}: {exc}') from None
        if max(speeds) > 0 and not table.has_speed:
            raise ValueError(f'--check = {options.check!r} has no speed axis for --speeds '
                             f'{options.speeds}')
    try:
        check_counts(options.repetitions, options.cycles)
    except ValueError as exc:
        raise ValueError(f'--{exc}') from None
    start = LAB_START
    if options.start is not None:
        try:
            x, y, heading = (float(v) for v in options.start.split(','))
        except ValueError:
            raise ValueError(f'--start = {options.start!r} must be X,Y,HEADING (metres, '
                             'metres, degrees)') from None
        if not all(math.isfinite(v) for v in (x, y, heading)):
            raise ValueError(f'--start = {options.start!r} must be finite numbers')
        start = (to_units(x), to_units(y), math.radians(heading))
        if options.in_process:
            check_lab_start(options.start, options.robot, start)
    if options.timeout is not None and not (options.timeout > 0
                                            and math.isfinite(options.timeout)):
        raise ValueError(f'--timeout = {options.timeout!r} must be a number of seconds > 0')
    if options.manual and options.lab:
        raise ValueError('--manual reads a tape measure: it cannot use --lab (a lab has a '
                         'tracker: use --pose-topic)')
    # flags a mode never reads are refused, not ignored
    given = [flag for flag, value in (('--lab', options.lab or None),
                                      ('--pose-topic', options.pose_topic),
                                      ('--gait-topic', options.gait_topic),
                                      ('--frame-topic', options.frame_topic),
                                      ('--timeout', options.timeout)) if value is not None]
    if options.in_process and given:
        raise ValueError(f'--in-process runs its own lab: it cannot use {given[0]} (that '
                         'calibrates through a running stamp_bridge and virtual_lab)')
    unread = [f for f in given if f in ('--lab', '--pose-topic', '--frame-topic')]
    if options.fast and unread:
        raise ValueError(f"--fast runs gaits through the lab's lab/run_gaits service: it cannot "
                         f'use {unread[0]} (no bridge, no tracker; the lab places the robot)')
    if options.output is not None:   # refused now, not after the first gait's measurement
        folder = os.path.dirname(options.output) or '.'
        if os.path.isdir(options.output):
            raise ValueError(f'--output = {options.output!r} is a folder: give the gait table '
                             'file to write')
        if not os.path.isdir(folder):
            raise ValueError(f'--output = {options.output!r}: {folder} is not a folder')
    options.gait_topic = options.gait_topic or 'gait_command'
    options.frame_topic = options.frame_topic or 'activation_frame'
    options.timeout = 30.0 if options.timeout is None else options.timeout
    return gaits, start


def check_lab_start(text, robot, start):
    """Refuse a --start (given in metres) the in-process lab cannot place, in metres."""
    # only --in-process checks its start in the lab, whose numba kernel is heavy: loaded here
    from . import lab as lab_module
    lab = lab_module.Lab()
    size = to_metres(lab.config.arena.arena_size)
    for value, axis in zip(start[:2], ('x', 'y')):
        if not 0.0 <= to_metres(value) <= size:
            raise ValueError(f"--start = {text!r}: {axis} = {to_metres(value):g} m is outside "
                             f"the lab's arena 0..{size:g} m")
    try:
        lab.check_placement(**{f'robot_{robot}': start})
    except ValueError as exc:
        raise ValueError(f'--start = {text!r}: {exc}') from None


def split_ros_args(argv):
    """(our arguments, rclpy's arguments) of a command line with --ros-args sections."""
    ours, ros, inside = [], [], False
    for arg in argv:
        if arg == '--ros-args':
            inside = True
            ros.append(arg)
        elif arg == '--' and inside:
            inside = False
            ros.append(arg)
        elif inside:
            ros.append(arg)
        else:
            ours.append(arg)
    return ours, ros


def main(argv=None):
    argv, ros_args = split_ros_args(sys.argv[1:] if argv is None else list(argv))
    options = build_parser().parse_args(argv)
    try:
        gaits, start = check_options(options)
    except ValueError as exc:
        print(f'calibrate: {exc}', file=sys.stderr)
        return 2
    if not options.in_process:
        # over ROS: rclpy and the node only here, the in-process path needs neither
        from .calibrate_node import main as node_main
        return node_main(options, gaits, start, ros_args, 'calibrate ' + ' '.join(argv))

    def factory():
        # the in-process lab, with its heavy numba kernel: loaded in this mode only
        from . import lab as lab_module
        return lab_source(lab_module.Lab(), options.robot, start)

    try:
        return measure(options, gaits, start, 'in-process', factory,
                       command='calibrate ' + ' '.join(argv))
    except KeyboardInterrupt:
        print('calibrate: interrupted; run the same command again to resume', file=sys.stderr)
        return 130


if __name__ == '__main__':
    sys.exit(main())
