"""The serial path and the in-process lab follow one set of rules (no processes, no ptys).

On the serial path each robot's emulated Stamp calls the lab node's RobotLink.on_pulse from its
own thread, a few ms apart from the other's, and the bridges run the CGA controller
(commands.Commander: the bridge's schedule and bumper debounce). In-process, lab.run_team runs
both robots in lockstep. Here both are driven pulse by pulse with chosen times, so the tests
are exact and fast:
- two robots pulsing a few ms apart push the box together as the lockstep pulse does: their
  holds are paired and resolved at once, so a serial trial at steady offsets is the in-process
  trial to rounding (before: each pulse was resolved alone, the partner standing, so pushes on
  two faces moved the box as lone pushes against the full box load and met the robot-robot
  rule one at a time: a team at NEAR_BOX scored 414 instead of 1018);
- endurance windows are the bridge's gait cycles, learned from its gait_cycle messages, not
  counts of frames since the last placement (before: the idle frames before a trial's start
  shifted the windows, and a lone pusher's box moved 130.8..135.0 units instead of 134.6);
- run_team reads the bumper as the bridge does (before: raw, undebounced, so its controller
  switched to the push cycle a gait cycle early, or on a contact the bridge never registers).
"""
import math
import types

from builtin_interfaces.msg import Time
import numpy as np
import pytest

from servobot_bridge import commands, frames
from servobot_bridge.emulator import Executed
from servobot_lab import lab as lab_core
from servobot_lab.lab_node import RobotLink, VirtualLab
from servobot_msgs.msg import GaitCycle
from servobot_testing.genes import WALK, chromosome

PULSE = 0.025
CYCLE = frames.PULSES_PER_CYCLE


class FakeStamp:
    """What RobotLink reads of its emulator: the frames executed so far."""

    def __init__(self):
        self.frames = []


def link(lab, name):
    """The lab node's RobotLink of robot `name`, on a fake Stamp."""
    robot_link = RobotLink.__new__(RobotLink)
    robot_link.node = types.SimpleNamespace(lab=lab)
    robot_link.name = name
    robot_link.servos = robot_link.t = None
    robot_link.frames_seen = 0
    robot_link.took_frame = False
    robot_link.emulator = FakeStamp()
    return robot_link


def stamp_pulse(robot_link, servos, t):
    """The Stamp executes a new frame (it arrived 1 ms before) and starts its pulse at t."""
    stamp = robot_link.emulator
    stamp.frames.append(Executed(len(stamp.frames), len(stamp.frames) % 256, servos, t - 0.001,
                                 t - 0.0005, servos))
    robot_link.on_pulse(servos, t)


# robots 4 units below and left of the box, facing it: they push two faces at once
PERPENDICULAR = dict(robot_a=(128.0, 112.0, math.pi / 2), robot_b=(112.0, 128.0, 0.0),
                     box=(125.0, 125.0))


def test_stamps_a_few_ms_apart_push_together_as_the_lockstep_pulse_does():
    sequence = list(frames.load_gait_table().cycle(16)) * 4
    lockstep = lab_core.Lab()
    lockstep.place(**PERPENDICULAR, rest_legs=True)
    for servos in sequence:
        lockstep.pulse_both({'a': servos, 'b': servos}, PULSE)
    serial = lab_core.Lab()
    serial.place(**PERPENDICULAR, rest_legs=True)
    links = {name: link(serial, name) for name in 'ab'}
    for k, servos in enumerate(sequence + [serial.gait_table.stand_still]):
        stamp_pulse(links['a'], servos, k * PULSE)            # b's Stamp 2 ms behind a's
        stamp_pulse(links['b'], servos, k * PULSE + 0.002)
    moved = np.array([lockstep.box_x - 125.0, lockstep.box_y - 125.0])
    assert moved.min() > 8.0                                   # both pushed their face
    # before: (14.76, 9.35) against the lockstep's (9.13, 9.38)
    assert serial.box_x - 125.0 == pytest.approx(moved[0], rel=0.05)
    assert serial.box_y - 125.0 == pytest.approx(moved[1], rel=0.05)
    assert serial.joint_pushes > 0
    assert serial.robot('a').endurance == serial.robot('b').endurance == 0


NEAR_BOX = dict(robot_a=(128.0, 104.0, math.pi / 2), robot_b=(104.0, 128.0, 0.0),
                box=(125.0, 125.0))


def serial_trial(lab, genes_a, genes_b, steps, offsets, idle_frames=60):
    """A team trial as deploy runs it over the serial path: both bridges (Commander) get one
    start time after `idle_frames` of standing, each Stamp pulses `offsets[r]` s after the
    pulse grid, the lab learns each run's schedule from its first GaitCycle."""
    bridges = {r: commands.Commander(lab.gait_table, period=PULSE, max_steps=steps)
               for r in 'ab'}
    t0 = 1000.0
    start = t0 + idle_frames * PULSE
    for r, chrom in (('a', genes_a), ('b', genes_b)):
        bridges[r].start(t0, start=start, max_steps=steps, chromosome=chrom)
    node = fake_lab_node(lab, offset=5000.0)
    links = {r: link(lab, r) for r in 'ab'}
    k = 0
    while t0 + k * PULSE <= start + (steps * CYCLE + 10) * PULSE:
        t = t0 + k * PULSE
        for r in sorted('ab', key=lambda r: offsets[r]):
            bridges[r].bumper(lab.bumper(r), t + offsets[r])
            frame = bridges[r].next_frame(t)
            stamp_pulse(links[r], frame.servos, t + offsets[r])
            if k == idle_frames + 1:
                VirtualLab._on_gait_cycle(node, r, GaitCycle(run=1, step=0,
                                                             scheduled=ros_time(start + 5000.0)))
        k += 1
    return lab.poses()['box'][:2]


@pytest.mark.parametrize('offsets', [{'a': 0.001, 'b': 0.003}, {'a': 0.004, 'b': 0.0}])
def test_a_serial_trial_at_steady_offsets_is_the_in_process_trial(offsets):
    team = chromosome([(18, 31)], WALK), chromosome(WALK, WALK)
    lab = lab_core.Lab()
    lab.place(**NEAR_BOX, rest_legs=True)
    box = serial_trial(lab, *team, 12, offsets)
    lab = lab_core.Lab()
    lab.place(**NEAR_BOX, rest_legs=True)
    trial = lab_core.run_team(lab, *team, max_steps=12, from_start_poses=False)
    # before (the old serial pulse, same bridges and offsets): the box ended 19 units off,
    # fitness 414 and 421 against 1018
    assert box == pytest.approx(tuple(trial.paths['box'][-1]), abs=1e-9)
    assert trial.fitness > 500.0 and trial.joint_pushes > 0


def test_a_lone_stamp_walks_as_its_own_pulses_do():
    """With one robot pulsing, stamp_pulse is lab.pulse: each hold walked when it ends."""
    table = frames.load_gait_table()
    one, two = lab_core.Lab(), lab_core.Lab()
    for lab in (one, two):
        lab.place(robot_a=(60.0, 60.0, 0.0), rest_legs=True)
    robot_link = link(two, 'a')
    stamp_pulse(robot_link, table.cycle(16)[0], 0.0)
    for k, servos in enumerate(list(table.cycle(16)) * 2):
        one.pulse('a', servos, PULSE)
        following = (list(table.cycle(16)) * 2 + [table.stand_still])[k + 1]
        stamp_pulse(robot_link, following, (k + 1) * PULSE)
    assert two.poses()['a'] == pytest.approx(one.poses()['a'], abs=1e-9)
    assert two.robot('a').cycles == one.robot('a').cycles == 2
    assert two.poses()['b'] == one.poses()['b']               # b has no Stamp: it stands


def fake_lab_node(lab, offset):
    """The parts of VirtualLab that _on_gait_cycle uses; ROS time = monotonic + offset."""
    import time as time_module

    def now():
        return types.SimpleNamespace(nanoseconds=int((time_module.monotonic() + offset) * 1e9))
    return types.SimpleNamespace(lab=lab, pulse_s=PULSE, _schedule_runs={},
                                 run_team=types.SimpleNamespace(busy=False),
                                 get_clock=lambda: types.SimpleNamespace(now=now))


def ros_time(seconds):
    return Time(sec=int(seconds), nanosec=int(round((seconds - int(seconds)) * 1e9)))


def lone_push_over_serial(idle_frames, learn_late=1):
    """Robot b pushes the box alone, driven by its bridge's Commander after `idle_frames`
    frames of standing since its placement; the lab learns the run's schedule from the
    bridge's first GaitCycle `learn_late` pulses after the run's start. Returns the box's x."""
    lab = lab_core.Lab()
    lab.place(robot_a=(40.0, 20.0, 0.0), robot_b=(104.0, 125.0, 0.0), box=(125.0, 125.0),
              rest_legs=True)
    steps = 10
    bridge = commands.Commander(lab.gait_table, period=PULSE, max_steps=steps)
    t0 = 1000.0            # the Stamp's clock (monotonic, s)
    start = t0 + idle_frames * PULSE
    bridge.start(t0, start=start, max_steps=steps, chromosome=chromosome(WALK, WALK))
    node = fake_lab_node(lab, offset=5000.0)
    robot_link = link(lab, 'b')
    k = 0
    while t0 + k * PULSE <= start + (steps * CYCLE + 10) * PULSE:
        t = t0 + k * PULSE
        bridge.bumper(lab.bumper('b'), t)
        frame = bridge.next_frame(t)
        stamp_pulse(robot_link, frame.servos, t + 0.003)
        if k == idle_frames + learn_late:   # the bridge's first GaitCycle of the run
            msg = GaitCycle(run=1, step=0, scheduled=ros_time(start + 5000.0))
            VirtualLab._on_gait_cycle(node, 'b', msg)
        k += 1
    assert lab.robot('b').endurance >= 3       # it pushed alone for several gait cycles
    return lab.box_x


def test_endurance_windows_are_the_bridges_gait_cycles_not_frames_since_placement():
    boxes = [lone_push_over_serial(idle) for idle in (40, 44, 50, 54, 62)]
    late = lone_push_over_serial(50, learn_late=3)
    lab = lab_core.Lab()
    lab.place(robot_a=(40.0, 20.0, 0.0), robot_b=(104.0, 125.0, 0.0), box=(125.0, 125.0),
              rest_legs=True)
    in_process = lab_core.run_team(lab, chromosome([(0, 31)], [(0, 31)]),
                                   chromosome(WALK, WALK), max_steps=10,
                                   from_start_poses=False)
    reference = in_process.paths['box'][-1][0]
    # before: 130.79..134.96 as the idle frames shifted the windows; in-process 134.59
    assert max(boxes) - min(boxes) < 0.1
    assert late == pytest.approx(boxes[2], abs=0.1)
    assert np.mean(boxes) == pytest.approx(reference, abs=0.1)


def test_a_gait_cycle_message_gives_the_schedule_on_the_labs_clock():
    lab = lab_core.Lab()
    node = fake_lab_node(lab, offset=5000.0)
    # gait cycle 3 of run 7 was due 3 cycles after the start at monotonic 1000.0
    msg = GaitCycle(run=7, step=3, scheduled=ros_time(5000.0 + 1000.0 + 3 * CYCLE * PULSE))
    VirtualLab._on_gait_cycle(node, 'a', msg)
    start, period = lab.robot('a').schedule
    assert start == pytest.approx(1000.0, abs=1e-3) and period == PULSE
    lab.set_schedule('a', 1.0, PULSE)
    VirtualLab._on_gait_cycle(node, 'a', msg)   # the same run again: kept as it stands
    assert lab.robot('a').schedule == (1.0, PULSE)
    with pytest.raises(ValueError, match=r'period = 2 s is out of range 0.001..1'):
        lab.set_schedule('a', 0.0, 2.0)
    # while an in-process trial holds the lab, a new run's cycle waits for none: the next retries
    later = GaitCycle(run=8, step=0, scheduled=ros_time(5000.0 + 2000.0))
    node.run_team.busy = True
    VirtualLab._on_gait_cycle(node, 'a', later)
    node.run_team.busy = False
    assert lab.robot('a').schedule == (1.0, PULSE) and node._schedule_runs['a'] == 7
    VirtualLab._on_gait_cycle(node, 'a', later)
    assert lab.robot('a').schedule[0] == pytest.approx(2000.0, abs=1e-3)


def bridge_lockstep(lab, genes_a, genes_b, steps):
    """Both robots as their stamp_bridges drive them (commands.Commander: the controller, the
    schedule, the bumper sampled at each status and debounced), pulsing in lockstep; the
    gaits robot a ran."""
    bridges = {r: commands.Commander(lab.gait_table, period=PULSE, max_steps=steps)
               for r in 'ab'}
    for r, chrom in (('a', genes_a), ('b', genes_b)):
        bridges[r].start(0.0, start=0.0, max_steps=steps, chromosome=chrom)
    gaits, held = [], None
    for k in range(steps * CYCLE + 1):
        sent = {}
        for r in 'ab':
            bridges[r].bumper(lab.bumper(r), k * PULSE)
            frame = bridges[r].next_frame(k * PULSE)
            sent[r] = frame.servos
            gaits += [start.gait for start in frame.cycle_starts if r == 'a']
        if held is not None:
            lab.pulse_both(held, PULSE)
        held = sent
    return gaits


@pytest.mark.parametrize('pose, team', [
    # a contact the bridge's debounce registers a pulse late, across a gait-cycle boundary
    ((105.36, 123.27, 0.088), ([(18, 31)], [(13, 31)])),
    # brief closures the debounce never registers
    ((102.92, 120.21, 0.214), ([(26, 31)], [(19, 31)])),
])
def test_run_team_reads_the_bumper_as_the_bridge_does(pose, team):
    place = dict(robot_a=pose, robot_b=(20.0, 20.0, 0.0), box=(125.0, 125.0))
    genes_a, genes_b = chromosome(*team), chromosome([(0, 31)], [(0, 31)])
    lab = lab_core.Lab()
    lab.place(**place, rest_legs=True)
    expected = bridge_lockstep(lab, genes_a, genes_b, 5)
    box = lab.poses()['box']
    lab = lab_core.Lab()
    lab.place(**place, rest_legs=True)
    trial = lab_core.run_team(lab, genes_a, genes_b, max_steps=5, from_start_poses=False)
    assert list(trial.gaits['a']) == expected    # before: the push cycle a cycle early
    assert tuple(trial.paths['box'][-1]) == box[:2]
