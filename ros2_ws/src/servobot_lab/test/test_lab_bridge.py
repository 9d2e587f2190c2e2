"""Across processes: virtual_lab, a real stamp_bridge on the lab's pty, and the tools on top.

- calibrate through the bridge and the lab's tracker topic recovers the lab's own motion (the
  in-process calibration of the same robot) within stated tolerances;
- the bumper: a team started on the bridge walks its robot into the box, the lab closes the
  robot's switch, the Stamp reports it, and the bridge's controller starts the push cycle at the
  next gait cycle.
"""
import math
import re
import subprocess
import sys

import pytest
from std_msgs.msg import Bool

from servobot_bridge.commands import ALIGN_TOLERANCE_PULSES
from servobot_bridge.frames import PULSES_PER_CYCLE
from servobot_lab import calibrate
from servobot_msgs.msg import GaitCycle, PlanarPose
from servobot_msgs.srv import PlaceLab, StartRun
from servobot_testing.genes import chromosome_msg
from servobot_testing.graph import TestGraph, latched

pytestmark = pytest.mark.slow   # processes and tens of seconds of real-time pulses

CALIBRATE = [sys.executable, '-m', 'servobot_lab.calibrate_cli']
GAITS = (0, 1, 16, 31)
# The serial path differs from the in-process one only by the pulses' real timing (the emulated
# Stamp's loop, missed windows that hold a frame longer) and so by which foot-slip draw lands on
# which footfall: a bias budget beside three standard errors of the two means.
BIAS_UNITS = 0.1
BIAS_DEG = 0.3
TRANSITION = re.compile(r'transition\s+(\d+) ->\s+(\d+):\s+(-?[\d.]+) units,\s+([+-][\d.]+) '
                        r'deg')
LINE = re.compile(r'gait\s+(\d+):\s+(-?[\d.]+) \+- ([\d.]+) units,\s+([+-][\d.]+) \+- '
                  r'([\d.]+) deg per cycle .*; (\d+) cycles\)')


@pytest.fixture()
def lab_and_bridge(processes, tmp_path):
    processes.lab_with_bridge()
    return tmp_path


def test_calibration_through_a_stamp_bridge_recovers_the_labs_motion(lab_and_bridge):
    tmp = lab_and_bridge
    args = ['--lab', '--robot', 'a', '--gaits', ','.join(map(str, GAITS)), '--repetitions',
            '2', '--cycles', '4', '-o', str(tmp / 'table.yaml'), '--timeout', '60']
    proc = subprocess.run(CALIBRATE + args, capture_output=True, text=True, timeout=400,
                          cwd=tmp)
    assert proc.returncode == 0, proc.stdout + proc.stderr + (tmp / 'bridge.log').read_text()
    measured = {int(m[1]): tuple(map(float, m.groups()[1:])) for m in LINE.finditer(proc.stdout)}
    assert sorted(measured) == list(GAITS), proc.stdout
    assert 'no table written' in proc.stdout    # a subset of gaits: no table
    truth = calibrate.calibrate_lab('a', repetitions=2, cycles=4, gaits=GAITS)
    for gait in GAITS:
        d, d_sd, t, t_sd, cycles = measured[gait]
        d0, d0_sd, t0, t0_sd = truth.results[gait].stats()[:4]
        n = truth.results[gait].cycles
        assert cycles == n == 6
        assert abs(d - d0) <= 3 * math.hypot(d_sd, d0_sd) / math.sqrt(n) + BIAS_UNITS, gait
        assert abs(t - t0) <= 3 * math.hypot(t_sd, t0_sd) / math.sqrt(n) + BIAS_DEG, gait
    assert measured[0][:4] == (0.0, 0.0, 0.0, 0.0)   # stand-still: no drift
    assert measured[1][2] > 10.0 and measured[31][2] < -10.0
    # the first cycles after another gait: chained GaitCommands, no stand-still between
    transitions = {(int(m[1]), int(m[2])): (float(m[3]), float(m[4]))
                   for m in TRANSITION.finditer(proc.stdout)}
    assert set(transitions) == set(truth.transitions)
    for pair, (d, t) in transitions.items():
        (d0, t0, _), = truth.transitions[pair]
        # one cycle each, whose slip spread is a walking cycle's (the largest measured); and
        # a single cycle's two boundaries carry the serial path's timing in full, which a
        # mean of many cycles divides: a cycle may start up to ALIGN_TOLERANCE_PULSES late
        # (seen under 2 busy loops: gait 16 after 8 measured 0.96 units long)
        d_sd = max(truth.results[g].stats().distance_sd for g in GAITS)
        t_sd = max(truth.results[g].stats().turn_sd for g in GAITS)
        late = ALIGN_TOLERANCE_PULSES / PULSES_PER_CYCLE
        assert abs(d - d0) <= 3 * math.sqrt(2) * d_sd + BIAS_UNITS + late * abs(d0), pair
        assert abs(t - t0) <= 3 * math.sqrt(2) * t_sd + BIAS_DEG + late * abs(t0), pair


class Harness(TestGraph):
    """The test's node: robot a's gait cycles and bumper, lab/place and the bridge's start."""

    def __init__(self):
        super().__init__('bumper_test')
        self.cycles = []
        self.bumper = []   # (ROS time of receipt, closed)
        self.node.create_subscription(GaitCycle, 'gait_cycle', self.cycles.append, 100)
        self.node.create_subscription(
            Bool, 'bumper', lambda m: self.bumper.append((self.now(), m.data)), latched())
        self.place = self.node.create_client(PlaceLab, 'lab/place')
        self.start = self.node.create_client(StartRun, 'start')

    def now(self):
        return self.node.get_clock().now().nanoseconds * 1e-9


def stamp(msg):
    return msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9


def test_the_bumper_starts_the_push_cycle_at_the_next_gait_cycle(lab_and_bridge):
    harness = Harness()
    try:
        place = PlaceLab.Request(set_robot_a=True, robot_a=PlanarPose(x=0.97, y=1.25, heading=0.0),
                                 rest_legs=True)
        assert harness.call(harness.place, place, 30.0).success
        harness.spin_until(lambda: harness.bumper and not harness.bumper[-1][1], 20.0,
                           "robot a's bumper open after the placement")
        # walk at the box's left face (19 cm away, ~2 gait cycles), then stand still
        request = StartRun.Request(chromosome=chromosome_msg([(16, 31)], [(0, 31)], ident=1),
                                   max_steps=8)
        response = harness.call(harness.start, request, 30.0)
        assert response.accepted, response.message
        try:
            harness.spin_until(lambda: any(c.last for c in harness.cycles), 60.0,
                               "the run's last gait cycle")
        except AssertionError as timeout:
            raise AssertionError(f"{timeout}; the bridge's log:\n"
                                 f"{(lab_and_bridge / 'bridge.log').read_text()}") from None
        closed = [t for t, state in harness.bumper if state]
        assert closed, 'the bumper closed when the robot reached the box'
        t_closed = closed[0]
        run = [c for c in harness.cycles if c.run == response.run]
        assert [c.step for c in run] == list(range(8))
        first_push = next(i for i, c in enumerate(run) if c.cycle == 1)
        assert first_push >= 1 and all(c.cycle == 0 and c.gait == 16 for c in run[:first_push])
        assert all(c.cycle == 1 and c.gait == 0 for c in run[first_push:])
        # the cycle that was running when the switch closed finished on the approach cycle, and
        # the very next one was the push cycle (t_closed is when this process received the
        # bumper message, later than the switch closed by a loaded host's delivery time)
        assert stamp(run[first_push - 1]) < t_closed
        assert stamp(run[first_push]) > t_closed - 0.5
        assert stamp(run[first_push]) - t_closed < 29 * response.pulse_period + 0.15
    finally:
        harness.close()
