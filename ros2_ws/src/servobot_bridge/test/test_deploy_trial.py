"""deploy's trial sequence without ROS and without waiting (servobot_bridge.deploy_trial):
whole trials on a fake clock that passes at once, against fake bridges, a fake lab and a fake
tracker: a trial to its end, and every way one ends early or never starts (cancel, stop,
e-stop, Ctrl-C, leaving the arena, a silent tracker, a lost link, a killed bridge, a bridge that
does not answer, bridges that are not running), placement by a prompt and by the lab. The
messages are the ones test_deploy_node.py finds in deploy's results across processes."""
import functools
import heapq
import itertools
import math
import types

import pytest

from servobot_bridge import deploy, deploy_trial
from servobot_msgs.msg import Chromosome, Team
from servobot_sim.units import to_metres
from servobot_testing.fake_log import FakeLog
from servobot_testing.genes import WALK, chromosome_msg, team_msg

CONFIG, TABLE = deploy.load_model('', '')
PERIOD = 0.025
CYCLE = 29 * PERIOD
T0 = 1000.0
LIMIT = 600.0   # s of fake time after which a test has hung
ROBOTS = deploy.ROBOTS
START_POSES = {e: (to_metres(x), to_metres(y), h)
               for e, (x, y, h) in deploy.start_poses(CONFIG).items()}


class FakeClock:
    """Time that passes only in wait(), at once; the events scheduled on the way fire in
    order, each at its time."""

    def __init__(self, t=T0):
        self.t = t
        self._events = []
        self._order = itertools.count()

    def now(self):
        return self.t

    def at(self, t, action):
        heapq.heappush(self._events, (t, next(self._order), action))

    def every(self, period, action):
        def tick():
            action()
            self.at(self.t + period, tick)
        self.at(self.t, tick)

    def _pass(self, seconds):
        end = self.t + seconds
        while self._events and self._events[0][0] <= end:
            t, _, action = heapq.heappop(self._events)
            self.t = max(self.t, t)
            action()
        self.t = end
        assert self.t < T0 + LIMIT, 'the trial never ended'

    def wait(self, seconds=None, until=None, timeout=None, poll=deploy_trial.POLL):
        if until is None:
            self._pass(seconds)
            return True
        end = None if timeout is None else self.t + timeout
        while True:
            if until():
                return True
            if end is not None and self.t > end:
                return False
            self._pass(poll)


class FakeBridges:
    """Two bridges: services that can be missing, start and stop that can go unanswered, gait
    cycles reported on the schedule from the start time (until `report_until`), and a link
    state in diagnostics at 1 Hz while `alive`."""

    def __init__(self, world):
        self.world = world
        self.services = {(r, s): True for r in ROBOTS for s in deploy_trial.SERVICES}
        self.answers = {r: True for r in ROBOTS}
        self.refusal = {r: '' for r in ROBOTS}
        self.period = {r: PERIOD for r in ROBOTS}
        self.link = {r: 'up' for r in ROBOTS}
        self.alive = {r: True for r in ROBOTS}
        self.report_until = {r: math.inf for r in ROBOTS}
        self.walking = {r: None for r in ROBOTS}   # the run a robot walks, None: it stands
        self.runs = {r: 0 for r in ROBOTS}
        self.starts, self.stops = [], []          # (time, requests) and times of the calls
        self.driving = {r: [f'/robot_{r}/stamp_bridge'] for r in ROBOTS}

    def ready(self, robot, service):
        return self.services[robot, service]

    def drivers(self, robot):
        return self.driving[robot]

    def service_name(self, robot, service):
        return f'/robot_{robot}/{service}'

    def start(self, requests, timeout):
        clock = self.world.clock
        self.starts.append((clock.t, requests))
        for dt, action in self.world.after_start:
            clock.at(requests['a'][1] + dt, action)
        self.world.after_start = []
        answers = {}
        for robot, (_chromosome, start, steps) in requests.items():
            if not (self.answers[robot] and self.services[robot, 'start']):
                answers[robot] = None
                continue
            if self.refusal[robot]:
                answers[robot] = types.SimpleNamespace(accepted=False, run=0,
                                                       message=self.refusal[robot],
                                                       pulse_period=self.period[robot])
                continue
            self.runs[robot] += 1
            run = self.walking[robot] = self.runs[robot]
            for k in range(steps):
                clock.at(start + k * CYCLE, functools.partial(self._cycle, robot, run, k, steps))
            answers[robot] = types.SimpleNamespace(accepted=True, run=run, message='',
                                                   pulse_period=self.period[robot])
        if None in answers.values():
            clock.wait(timeout)   # a call nobody answers takes its timeout
        return answers

    def _cycle(self, robot, run, step, steps):
        if self.walking[robot] == run and step <= self.report_until[robot]:
            self.world.runner.on_gait_cycle(robot, run, step, 16, 0, False, step == steps - 1,
                                            self.world.clock.t)

    def stop(self, timeout):
        self.stops.append(self.world.clock.t)
        missing = [r for r in ROBOTS if not (self.answers[r] and self.services[r, 'stop'])]
        for robot in ROBOTS:
            if robot not in missing:
                self.walking[robot] = None
        if missing:
            self.world.clock.wait(timeout)
        return missing

    def kill(self, robot):
        """A killed bridge: its services stay in the graph, nothing answers or reports."""
        self.answers[robot] = self.alive[robot] = False
        self.report_until[robot] = -1


class FakeLab:
    """The lab's lab/place: puts the robots and the box where it is asked (the tracker sees
    them there from its next pose)."""
    name = '/lab/place'

    def __init__(self, world):
        self.world = world
        self.up, self.answers, self.refusal = True, True, ''
        self.requests = []

    def ready(self):
        return self.up

    def place(self, poses, timeout):
        self.requests.append(poses)
        if not self.answers:
            self.world.clock.wait(timeout)
            return None
        if self.refusal:
            return types.SimpleNamespace(success=False, message=self.refusal)
        for entity, (x, y, heading) in poses.items():
            self.world.poses[entity] = (to_metres(x), to_metres(y), heading)
        return types.SimpleNamespace(success=True, message='')


class World:
    """A runner with its fakes: the tracker publishes every pose at 40 Hz (but the muted)."""

    def __init__(self, **settings):
        self.clock = FakeClock()
        self.poses = dict(START_POSES)     # metres, rad: where the tracker sees them
        self.muted = set()
        self.settings = deploy.Settings(**settings)
        self.log = FakeLog()
        self.bridges = FakeBridges(self)
        self.lab = FakeLab(self)
        self.runner = deploy_trial.TrialRunner(
            self.settings, CONFIG, TABLE, self.bridges, self.lab, self.clock, self.log,
            {e: f'/tracker/{deploy.NAMES[e]}/pose' for e in deploy.ENTITIES}, '/estop')
        self.feedback = []
        self.cancel = False
        self.after_start = []
        self.clock.every(0.025, self._track)
        self.clock.every(1.0, self._diagnostics)

    def _track(self):
        for entity, (x, y, heading) in self.poses.items():
            if entity not in self.muted:
                self.runner.on_pose(entity, 'arena', self.clock.t, x, y, heading)

    def _diagnostics(self):
        for robot in ROBOTS:
            if self.bridges.alive[robot]:
                self.runner.on_link_state(robot, self.bridges.link[robot])

    def run(self, goal_msg):
        return self.runner.run(goal_msg, lambda: self.cancel,
                               lambda *row: self.feedback.append(row))

    def at(self, dt, action):
        """Do `action` dt s after the next trial's shared start time (its first gait cycle)."""
        self.after_start.append((dt, action))

    def start_time(self, k=-1):
        return self.bridges.starts[k][1]['a'][1]


def goal(max_steps=3, from_start_poses=False, robot_a=Chromosome.ROBOT_A, stage=Team.STAGE_TEAM):
    """Both robots walk straight, approach and push."""
    team = team_msg(chromosome_msg(WALK, WALK, robot=robot_a),
                    chromosome_msg(WALK, WALK, robot=Chromosome.ROBOT_B), stage=stage)
    return types.SimpleNamespace(team=team, max_steps=max_steps,
                                 from_start_poses=from_start_poses)


def assert_stands(world, since):
    """Both robots were told to stand after `since` and walk no more."""
    assert any(t >= since for t in world.bridges.stops), world.bridges.stops
    assert world.bridges.walking == {'a': None, 'b': None}


def test_a_trial_runs_its_gait_cycles_from_one_start_time_to_its_measured_end():
    world = World()
    record = world.run(goal(max_steps=3))
    assert record.success and record.end_reason == 'max_steps' and record.steps == 3
    (t_call, requests), = world.bridges.starts
    start = requests['a'][1]
    assert requests['b'][1] == start == pytest.approx(t_call + 1.0)   # start_delay
    assert [r[2] for r in requests.values()] == [3, 3]
    assert requests['a'][0] is not requests['b'][0]   # each robot its own chromosome
    assert [row[0] for row in world.feedback] == [1, 2, 3]
    assert [t for _, _, t, _ in world.feedback] == pytest.approx(
        [start + k * CYCLE for k in (1, 2, 3)])
    assert len(record.rows) == 4 and record.times[:3] == pytest.approx(
        [start + k * CYCLE for k in range(3)])
    assert record.times[3] >= start + 3 * CYCLE + 0.3             # measured settle_time after
    assert record.gaits == {'a': [16, 16, 16], 'b': [16, 16, 16]}
    assert record.contact == {'a': [False] * 3, 'b': [False] * 3}
    assert record.fitness == 0.0 and math.isfinite(record.predicted_fitness)
    assert record.worst_offset_pulses == 0
    assert record.message.startswith('3 of 3 gait cycles: max_steps; measured fitness 0.0 (box '
                                     'at (1.2500, 1.2500) m')
    assert record.message.endswith('cycles skipped to keep the schedule: robot_a 0, robot_b '
                                   '0); both robots stand')
    assert world.bridges.stops == []   # they stand by themselves after their last cycle
    assert world.log.text('info')[0].startswith(f'trial: 3 gait cycles (2.2 s) from {start:.3f}'
                                                ', robot_a run 1, robot_b run 1; predicted')
    assert world.runner.trials == 1 and world.runner.last_result.startswith('max_steps: 3 of 3')
    level, message, values = world.runner.status()
    assert (level, message, values['state'], values['trials']) == ('ok', 'idle', 'idle', 1)
    assert not world.runner.active


def test_goals_it_cannot_run_are_refused_with_the_reason_and_nothing_moves():
    world = World()
    record = world.run(goal(robot_a=Chromosome.ROBOT_B))
    assert record.end_reason == 'rejected' and record.steps == 0
    assert 'team.robot_a.robot = 1 must be 0 (Chromosome.ROBOT_A)' in record.message
    solo = goal(stage=Team.STAGE_APPROACH)
    solo.team.robot_a = Chromosome(robot=Chromosome.ROBOT_A)
    assert 'this server runs stage 2 only' in world.run(solo).message
    world.bridges.period['b'] = 0.0257
    record = world.run(goal())
    assert record.end_reason == 'rejected' and math.isfinite(record.predicted_fitness)
    assert record.message == ("the bridges' pulse periods differ (25 and 25.7 ms): give both "
                              'the same baud and stop bits')
    world.bridges.period['b'] = PERIOD
    world.bridges.refusal['a'] = 'e-stop engaged: release /estop before starting a run'
    record = world.run(goal())
    assert record.message == ('robot_a refused the start: e-stop engaged: release /estop '
                              'before starting a run')
    assert len(world.bridges.stops) == 2 and not world.feedback
    assert world.runner.trials == 4


def test_cancel_ends_the_trial_and_stands_both_robots_at_once():
    world = World()
    world.at(2.0, lambda: setattr(world, 'cancel', True))
    record = world.run(goal(max_steps=60))
    assert record.end_reason == 'cancelled' and not record.success
    assert record.steps == 3 and len(record.rows) == record.steps + 1
    assert record.message.startswith('3 of 60 gait cycles: cancelled (cancelled by the client)')
    assert 'both robots stand' in record.message
    assert_stands(world, world.start_time() + 2.0)
    assert world.bridges.stops[0] - (world.start_time() + 2.0) <= deploy_trial.POLL + 1e-9


def test_the_stop_service_stands_every_robot_and_stops_the_trial():
    world = World()
    answers = []
    world.at(2.0, lambda: answers.append(world.runner.stop_service()))
    record = world.run(goal(max_steps=60))
    assert answers == [(True, 'robot_a and robot_b stand')]
    assert 'stop service: robot_a and robot_b stand' in world.log.text('warning')
    assert record.end_reason == 'stopped' and '(stop service)' in record.message
    assert_stands(world, world.start_time() + 2.0)
    world.bridges.answers['b'] = False   # idle: it only stands them, and says who did not answer
    assert world.runner.stop_service() == (False, 'no answer to stop from robot_b')


def test_the_estop_stands_every_robot_and_refuses_trials_until_released():
    world = World()
    world.at(2.0, lambda: world.runner.on_estop(True))
    record = world.run(goal(max_steps=60))
    assert record.end_reason == 'stopped' and '(e-stop on /estop)' in record.message
    assert_stands(world, world.start_time() + 2.0)
    assert world.log.text('error') == ['e-stop engaged (/estop): every robot stands; trials '
                                       'refused until it is released']
    record = world.run(goal())
    assert record.end_reason == 'rejected'
    assert record.message == 'e-stop engaged (/estop): publish false on /estop to release it'
    assert world.runner.status()[:2] == ('error', 'e-stop engaged (/estop)')
    world.runner.on_estop(False)
    assert world.run(goal(max_steps=1)).success


def test_ctrl_c_ends_a_running_trial_stopped_and_both_stand():
    world = World()
    assert not world.runner.request_stop('deploy is shutting down')   # idle: nothing to stop
    world.at(2.0, lambda: world.runner.request_stop('deploy is shutting down'))
    record = world.run(goal(max_steps=60))
    assert record.end_reason == 'stopped' and '(deploy is shutting down)' in record.message
    assert_stands(world, world.start_time() + 2.0)


def test_leaving_the_arena_ends_the_trial_as_the_paper_does():
    world = World()
    world.at(2.0, lambda: world.poses.update(box=(-0.05, 1.25, 0.0)))
    record = world.run(goal(max_steps=60))
    assert record.success and record.end_reason == 'left_arena'
    assert record.message.startswith(f'{record.steps} of 60 gait cycles: left_arena (box left '
                                     'the arena at (-0.050, 1.250) m')
    assert record.fitness == 0.0 and to_metres(record.rows[-1]['box'][0]) == -0.05
    assert_stands(world, world.start_time() + 2.0)


def test_a_silent_tracker_aborts_the_trial_and_both_stand():
    world = World(tracker_timeout=1.0)
    world.at(2.0, lambda: world.muted.add('box'))
    record = world.run(goal(max_steps=60))
    assert record.end_reason == 'tracker_silent'
    assert 'tracker: no box pose (silent for 1.0' in record.message
    assert 'tracker_timeout 1 s' in record.message
    # silent: no pose for tracker_timeout after the last one (up to a tracker period before)
    assert world.bridges.stops[0] >= world.start_time() + 2.0 + 1.0 - 0.025
    assert math.isfinite(record.fitness)   # from the last box pose, dated in the message
    assert 'measured fitness 0.0' in record.message and 's after the end' in record.message
    assert_stands(world, world.start_time() + 2.0)
    # the next goal waits for the tracker, then says which poses are missing
    t0 = world.clock.t
    record = world.run(goal())
    assert record.end_reason == 'tracker_silent' and world.clock.t - t0 >= 1.0 + 2.0
    assert record.message == 'no fresh tracker pose on /tracker/box/pose (tracker_timeout 1 s)'
    assert not world.bridges.starts[1:]


def test_a_lost_link_aborts_the_trial_naming_the_robot_and_its_link_state():
    world = World()
    world.bridges.report_until['b'] = 2
    world.at(2.0, lambda: world.bridges.link.update(b='reconnecting'))
    record = world.run(goal(max_steps=60))
    assert record.end_reason == 'link_lost' and not record.success
    assert record.message.startswith(f'{record.steps} of 60 gait cycles: link_lost (robot_b: '
                                     'its bridge reported no gait cycle 3 ')
    assert 'after it was due (link_timeout 1.5 s); its link_state: reconnecting)' \
        in record.message
    assert world.bridges.stops[0] >= world.start_time() + 3 * CYCLE + 1.5
    assert_stands(world, world.start_time())
    assert record.gaits['b'][:3] == [16, 16, 16] and set(record.gaits['b'][3:]) <= {0}
    # the next goal is refused while the link is not up
    record = world.run(goal())
    assert record.message == ("robot_b's serial link is 'reconnecting' (its bridge's "
                              'diagnostics): check the Stamp, its cable and port')


def test_a_killed_bridge_aborts_the_trial_and_the_next_goal_says_it_is_silent():
    world = World()
    world.at(2.0, lambda: world.bridges.kill('b'))
    record = world.run(goal(max_steps=60))
    assert record.end_reason == 'link_lost' and 'robot_b: its bridge reported no gait cycle' \
        in record.message
    assert record.message.endswith('robot_b did not answer stop (it stands on its own once its '
                                   'Stamp hears nothing)')
    assert world.bridges.walking['a'] is None
    world.clock.wait(3.5)
    record = world.run(goal())
    assert record.end_reason == 'rejected'
    assert record.message.startswith("robot_b's bridge is silent: no diagnostics for ")
    assert record.message.endswith(' s (is it running?)') and not world.bridges.starts[1:]


def test_a_bridge_that_does_not_answer_start_refuses_the_trial_and_both_stand():
    world = World()
    world.bridges.answers['b'] = False
    record = world.run(goal())
    assert record.end_reason == 'rejected'
    assert record.message == 'robot_b did not answer start within 0.8 s'
    assert world.bridges.stops and world.bridges.walking['a'] is None
    assert math.isfinite(record.predicted_fitness) and not world.feedback


def test_bridges_that_are_not_running_refuse_a_goal_naming_the_service():
    world = World()
    world.bridges.services['a', 'start'] = False
    t0 = world.clock.t
    record = world.run(goal())
    assert record.end_reason == 'rejected'
    assert record.message == "robot_a's bridge is not running: no /robot_a/start service"
    assert world.clock.t - t0 >= deploy_trial.SERVICE_WAIT   # a bridge coming up has that long
    level, message, values = world.runner.status()
    assert level == 'warn' and 'no /robot_a/start or /robot_a/stop service' in message
    assert (values['robot_a_services'], values['robot_b_services']) == ('not seen', 'seen')
    # a cancel ends that wait at once
    world.clock.at(world.clock.t + 1.0, lambda: setattr(world, 'cancel', True))
    t0 = world.clock.t
    record = world.run(goal())
    assert record.end_reason == 'cancelled'
    assert record.message == 'cancelled by the client, before the trial started'
    assert world.clock.t - t0 == pytest.approx(1.0, abs=0.05)


def test_two_bridges_for_one_robot_refuse_goals_until_one_is_gone():
    world = World()
    world.bridges.driving['b'] = ['/robot_b/stamp_bridge', '/robot_b/stamp_bridge']
    record = world.run(goal())
    assert record.end_reason == 'rejected' and not world.bridges.starts
    assert record.message == ('2 bridges drive robot_b on this graph (nodes '
                              '/robot_b/stamp_bridge, /robot_b/stamp_bridge): refusing goals '
                              'until one is gone')
    world.bridges.driving['b'] = ['/robot_b/stamp_bridge']
    assert world.run(goal()).end_reason == 'max_steps'


def test_a_bridge_without_diagnostics_refuses_a_goal():
    world = World()
    world.bridges.alive['b'] = False
    world.runner._link_state.clear()
    record = world.run(goal())
    assert record.message == "robot_b's bridge published no diagnostics within 3 s"


def test_on_hardware_it_prompts_and_waits_for_the_start_poses():
    world = World()
    world.poses['box'] = (1.05, 1.25, 0.0)   # 20 cm off
    world.clock.at(T0 + 25.0, lambda: world.poses.update(box=START_POSES['box']))
    record = world.run(goal(max_steps=2, from_start_poses=True))
    assert record.success and record.steps == 2
    prompts = world.log.text('warning')
    assert len(prompts) == 3   # every PROMPT_EVERY s while it waits
    assert all(p.startswith('place the robots and the box at their start poses') and
               'box at (1.250, 1.250) m' in p and
               p.endswith('Now: box at (1.050, 1.250) m: 0.200 m and 0 deg off') for p in prompts)
    assert world.bridges.starts[0][0] >= T0 + 25.0 + deploy.PLACEMENT_HOLD
    assert not world.lab.requests
    # placement_timeout: it gives up, saying what is off
    world = World(placement_timeout=5.0)
    world.poses['box'] = (1.05, 1.25, 0.0)
    record = world.run(goal(from_start_poses=True))
    assert record.end_reason == 'rejected' and not world.bridges.starts
    assert record.message == ('the start poses were not reached within 5 s: box at (1.050, '
                              '1.250) m: 0.200 m and 0 deg off')


def test_a_cancel_while_it_waits_for_the_start_poses_stands_both():
    world = World()
    world.poses['a'] = (0.5, 0.5, 0.0)
    world.clock.at(T0 + 3.0, lambda: setattr(world, 'cancel', True))
    record = world.run(goal(from_start_poses=True))
    assert record.end_reason == 'cancelled'
    assert record.message == 'cancelled by the client, before the trial started'
    assert world.bridges.stops and not world.bridges.starts


def test_in_the_lab_it_places_the_start_poses_by_lab_place():
    world = World(placement='lab')
    world.poses.update(a=(0.5, 0.5, 1.0), box=(2.0, 2.0, 0.0))
    record = world.run(goal(max_steps=2, from_start_poses=True))
    assert record.success, record.message
    assert world.lab.requests == [deploy.start_poses(CONFIG)]
    assert not world.log.text('warning')   # no prompt: nobody is there to place them
    assert to_metres(record.rows[0]['a'][0]) == pytest.approx(START_POSES['a'][0])
    world.lab.refusal = 'robot_a: inside the box'
    record = world.run(goal(from_start_poses=True))
    assert record.message == 'lab/place refused the start poses: robot_a: inside the box'
    world.lab.refusal, world.lab.answers = '', False
    record = world.run(goal(from_start_poses=True))
    assert record.message == "placement 'lab': /lab/place did not answer (is virtual_lab running?)"
    world.lab.up = False
    record = world.run(goal(from_start_poses=True))
    assert record.message == "placement 'lab': no /lab/place service (is virtual_lab running?)"
    assert record.end_reason == 'rejected' and len(world.bridges.starts) == 1


def test_a_fault_inside_a_trial_stands_both_robots_and_leaves_the_runner_idle():
    world = World()

    def broken(requests, timeout):
        raise RuntimeError('the bridge port broke')
    world.bridges.start = broken
    with pytest.raises(RuntimeError):
        world.run(goal())
    assert not world.runner.active and world.runner.status()[2]['state'] == 'idle'
    record = world.runner.fault(RuntimeError('the bridge port broke'))
    assert record.end_reason == 'stopped'
    assert record.message == 'internal error: RuntimeError: the bridge port broke'
    assert world.bridges.stops and world.runner.trials == 1
    assert 'run_team: standing both robots after the internal error' in world.log.text('warning')


def test_the_tracker_must_publish_in_the_arena_frame():
    world = World()
    world.clock.wait(0.1)
    for _ in range(3):
        world.runner.on_pose('box', 'camera', T0 + 5.0, 1.0, 1.0)
    world.runner.on_pose('a', 'arena', T0 + 5.0, math.nan, 1.0, 0.0)
    assert world.log.text('error') == [
        "/tracker/box/pose: pose in frame 'camera' ignored; the tracker must publish in frame "
        "'arena' (metres, origin at the corner the robots start in)"]
    assert world.runner.view.latest('box').stamp < T0 + 5.0
    assert world.runner.view.latest('a').stamp < T0 + 5.0


def test_its_status_follows_a_running_trial():
    world = World()
    seen = []
    world.at(1.0, lambda: seen.append(world.runner.status()))
    world.run(goal(max_steps=4))
    level, message, values = seen[0]
    assert (level, message, values['state'], values['step']) == ('ok', 'running', 'running', 2)
    assert values['worst_offset_pulses'] == 0 and values['placement'] == 'wait'
    assert values['robot_a_link_state'] == 'up' and float(values['tracker_box_age_s']) < 0.03
    world.muted.add('b')
    world.clock.wait(1.0)
    level, message, _ = world.runner.status()
    assert level == 'warn' and message == 'idle: tracker silent: robot_b'
