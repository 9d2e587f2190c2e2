"""Deterministic test messages for servobot_inspect's tests: message i of each kind is a pure
function of i.

The test publisher process (inspect_publisher) publishes them and logs what it published; the
tests rebuild the same messages from the logged indices and compare them with what a bag or a
subscriber holds. Also: the inspect executable's path, a child process whose output lines are
collected (Proc), and an environment without the workspace.
"""
import math
import os
import pathlib
import subprocess
import threading
import time

from geometry_msgs.msg import PoseStamped
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from servobot_msgs.msg import ArenaState, Chromosome, Gene, GenerationStats, RobotState, Team

ROOT = pathlib.Path(__file__).resolve().parents[2]  # the checkout (testing/servobot_testing)
INSTALL = ROOT / 'ros2_ws' / 'install'
INSPECT = INSTALL / 'servobot_inspect' / 'lib' / 'servobot_inspect' / 'inspect'

RELIABLE = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=50,
                      reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.VOLATILE)
LATCHED = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1,
                     reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)
BEST_EFFORT = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=50,
                         reliability=ReliabilityPolicy.BEST_EFFORT,
                         durability=DurabilityPolicy.VOLATILE)

# kind: (topic, type name, class, QoS, published every Nth tick)
KINDS = {
    'stats': ('/generation_stats', 'servobot_msgs/msg/GenerationStats', GenerationStats,
              RELIABLE, 1),
    'arena': ('/arena_state', 'servobot_msgs/msg/ArenaState', ArenaState, RELIABLE, 1),
    'team': ('/elite_team', 'servobot_msgs/msg/Team', Team, LATCHED, 5),
    'pose': ('/robot_a/pose', 'geometry_msgs/msg/PoseStamped', PoseStamped, BEST_EFFORT, 1),
}
TOPIC_KIND = {spec[0]: kind for kind, spec in KINDS.items()}


def _stamp(header, i, frame):
    header.stamp.sec = 1_700_000_000 + i
    header.stamp.nanosec = (i * 7919) % 1_000_000_000
    header.frame_id = frame


def _chromosome(robot, i):
    msg = Chromosome()
    msg.robot = robot
    msg.id = i * 3 + robot
    msg.approach_cycle = [Gene(turn=(i + k + robot) % 32, repetitions=(i * k + 1) % 32)
                          for k in range(9)]
    msg.push_cycle = [Gene(turn=(3 * i + k) % 32, repetitions=(k * k + robot) % 32)
                      for k in range(9)]
    msg.fitness = float('nan') if (i + robot) % 4 == 0 else 100.0 + i * 0.5 + robot
    return msg


def _robot(robot, i):
    msg = RobotState()
    _stamp(msg.header, i, 'arena')
    msg.step = i % 201
    msg.robot = robot
    msg.present = not (robot == 1 and i % 6 == 0)
    msg.x = 10.0 + i * 0.731 + robot
    msg.y = 5.0 + i * 0.417 - robot
    msg.heading = math.remainder(0.05 * i + robot * math.pi / 2, 2 * math.pi)
    msg.endurance = i % 5
    msg.cycle = (i // 10) % 2
    msg.gene = i % 9
    msg.repetition = i % 31
    msg.turn = (16 + i) % 32
    msg.box_contact = i % 3 == 0
    return msg


def make(kind, i):
    """Message i of `kind`."""
    if kind == 'stats':
        msg = GenerationStats()
        _stamp(msg.header, i, '')
        msg.stage = 1 if i < 5 else 2
        msg.generation = i
        msg.punctuated = i % 5 == 0
        msg.partner_scheme = '' if i < 5 else 'pal'
        msg.elite_team_fitness = 0.0 if i < 5 else 1000.25 + 37.5 * i
        msg.best_so_far_team_fitness = 0.0 if i < 5 else 1000.25 + 40.0 * i
        msg.elite_fitness_a = 125.0 + i / 3
        msg.elite_fitness_b = 124.0 + i / 7
        msg.best_so_far_fitness_a = 130.0 + i
        msg.best_so_far_fitness_b = 131.0 + i
        msg.mean_fitness_a = 60.0 + i * 0.1
        msg.mean_fitness_b = 61.0 - i * 0.1
        msg.alpha_a = i % 7
        msg.alpha_b = -1 if i % 3 else i
        msg.trials = 4096 * i + 17
        msg.wall_time = 0.013 * i
        return msg
    if kind == 'arena':
        msg = ArenaState()
        _stamp(msg.header, i, 'arena')
        msg.step = i % 201
        msg.stage = 2
        msg.robot_a = _robot(0, i)
        msg.robot_b = _robot(1, i)
        msg.box_x = 125.0 + i * 0.11
        msg.box_y = 125.0 + i * 0.09
        msg.finished = i % 50 == 49
        msg.fitness = (msg.box_x - 125.0) * (msg.box_y - 125.0)
        return msg
    if kind == 'team':
        msg = Team()
        msg.robot_a = _chromosome(0, i)
        msg.robot_b = _chromosome(1, i)
        msg.fitness = 14000.0 + i
        msg.stage = 2
        msg.generation = i
        msg.partner_scheme = 'pal-sampled'
        return msg
    if kind == 'pose':
        msg = PoseStamped()
        _stamp(msg.header, i, 'arena')
        msg.pose.position.x = 10.0 + i
        msg.pose.position.y = 5.0 - i
        msg.pose.position.z = 0.25
        msg.pose.orientation.z = math.sin(0.01 * i)
        msg.pose.orientation.w = math.cos(0.01 * i)
        return msg
    raise ValueError(f'unknown kind {kind}')


def same(a, b):
    """Plain values equal, NaN equal to NaN."""
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(same(a[k], b[k]) for k in a)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    return type(a) is type(b) and a == b or (
        isinstance(a, (int, float)) and isinstance(b, (int, float))
        and not isinstance(a, bool) and not isinstance(b, bool) and a == b)


def workspace_free_env(env=None):
    """This environment without any path into the workspace (no servobot_msgs anywhere)."""
    env = dict(os.environ if env is None else env)
    workspace = str(ROOT / 'ros2_ws')
    for key in ('PYTHONPATH', 'AMENT_PREFIX_PATH', 'CMAKE_PREFIX_PATH', 'LD_LIBRARY_PATH',
                'COLCON_PREFIX_PATH', 'PATH'):
        if key in env:
            kept = [p for p in env[key].split(os.pathsep) if p and not p.startswith(workspace)]
            env[key] = os.pathsep.join(kept)
    return env


class Proc:
    """A child process whose output lines are collected as they come."""

    def __init__(self, cmd, **kwargs):
        self.cmd = cmd
        self.popen = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                      text=True, **kwargs)
        self.out, self.err = [], []
        self._threads = [threading.Thread(target=self._pump, args=(s, lines), daemon=True)
                         for s, lines in ((self.popen.stdout, self.out),
                                          (self.popen.stderr, self.err))]
        for thread in self._threads:
            thread.start()

    @staticmethod
    def _pump(stream, lines):
        for line in stream:
            lines.append(line.rstrip('\n'))

    def wait_for(self, lines, text, timeout):
        """Until one of `lines` (self.out or self.err) holds `text`; fails once the process
        has exited without printing it (all its output read) or at the deadline."""
        def seen():
            return any(text in line for line in list(lines))
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if seen():
                return
            if self.popen.poll() is not None:
                for thread in self._threads:   # its last lines: read to the end of its pipes
                    thread.join(5)
                if seen():
                    return
                break
            time.sleep(0.05)
        raise AssertionError(f'{self.cmd[1:3]} never printed {text!r}; stdout: {self.out[-5:]}'
                             f' stderr: {self.err[-10:]}')

    def finish(self, timeout=60):
        rc = self.popen.wait(timeout)
        for thread in self._threads:
            thread.join(5)
        return rc

    def stop(self):
        if self.popen.poll() is None:
            self.popen.kill()
        self.finish(10)
