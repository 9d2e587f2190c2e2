"""deploy's rules without ROS (servobot_bridge.deploy): the tracker's liveness by message age,
the start poses and their tolerances, and one trial's monitor: gait cycles paired by step, the
worst start offset, per-cycle bumper contact, the rows, and every way a trial ends."""
import math

import pytest

from servobot_bridge import deploy
from servobot_sim import arena_config, team_trial

CONFIG = arena_config.ArenaConfig()
PERIOD = 0.025
CYCLE = 29 * PERIOD
START = 1000.0


def settings(**kw):
    return deploy.Settings(**{'tracker_timeout': 0.5, 'link_timeout': 1.5, **kw})


def test_settings_refuse_values_out_of_range_naming_them():
    assert settings().placement == 'wait'
    for name, value, words in (('tracker_timeout', 0.0, 'tracker_timeout = 0.0 is out of '
                                'range 0.05..10 s'),
                               ('link_timeout', math.nan, 'link_timeout = nan'),
                               ('position_tolerance', 2.0, 'out of range 0.001..0.5 m'),
                               ('start_delay', True, 'start_delay = True')):
        with pytest.raises(ValueError, match=words):
            settings(**{name: value})
    with pytest.raises(ValueError, match="placement = 'camera' must be 'wait'"):
        settings(placement='camera')


def test_liveness_is_message_age_and_a_repeated_pose_is_not_fresh():
    view = deploy.TrackerView()
    assert view.age('box', 0.0) == math.inf
    assert view.add('box', 10.0, 10.01, 125.0, 125.0)
    assert view.age('box', 10.31) == pytest.approx(0.3)
    # a latched or re-sent last pose: same stamp, arriving later, is not fresh
    assert not view.add('box', 10.0, 11.0, 125.0, 125.0)
    assert not view.add('box', 9.0, 11.0, 125.0, 125.0)
    assert view.age('box', 11.0) == pytest.approx(0.99) and view.stale['box'] == 2
    assert [e for e, _ in view.silent(11.0, 0.5)] == ['a', 'b', 'box']
    assert view.add('box', 10.9, 11.0, 126.0, 125.0)
    assert [e for e, _ in view.silent(11.0, 0.5)] == ['a', 'b']


def test_samples_nearest_a_time_once_one_after_it_arrived():
    view = deploy.TrackerView()
    for k in range(5):
        view.add('a', 10.0 + 0.025 * k, 10.0 + 0.025 * k, float(k), 0.0)
    assert view.at('a', 10.051).x == 2.0
    assert view.at('a', 10.064).x == 3.0
    assert view.at('a', 10.2) is None            # nothing captured after it yet
    assert view.first_after('a', 10.051).x == 3.0
    assert view.at('a', 9.0).x == 0.0


def place(view, t, a=None, b=None, box=None):
    poses = deploy.start_poses(CONFIG)
    for entity, pose in (('a', a), ('b', b), ('box', box)):
        x, y, h = pose or poses[entity]
        view.add(entity, t, t, x, y, h)


def test_start_poses_within_the_tolerances_and_the_prompt():
    s = settings()
    view = deploy.TrackerView()
    placed, off = deploy.placement_offsets(view, CONFIG, s, 0.0)
    assert not placed and {e for e, _ in off} == {'a', 'b', 'box'}
    place(view, 1.0, a=(12.5, 5.0, 0.1), box=(125.0, 129.0, 0.0))   # 2.5 cm, 4 cm off
    placed, off = deploy.placement_offsets(view, CONFIG, s, 1.1)
    assert not placed and [e for e, _ in off] == ['box']
    assert '0.040 m and 0 deg off' in off[0][1]
    place(view, 2.0, b=(5.0, 10.0, math.pi / 2 + 0.3))               # 17 deg off
    placed, off = deploy.placement_offsets(view, CONFIG, s, 2.1)
    assert [e for e, _ in off] == ['b'] and '17 deg off' in off[0][1]
    place(view, 3.0)
    assert deploy.placement_offsets(view, CONFIG, s, 3.1)[0]
    assert not deploy.placement_offsets(view, CONFIG, s, 3.6)[0]     # the tracker went silent
    prompt = deploy.placement_prompt(CONFIG, s, off)
    assert 'robot_a at (0.100, 0.050) m facing 0 deg' in prompt
    assert 'robot_b at (0.050, 0.100) m facing 90 deg' in prompt
    assert 'box at (1.250, 1.250) m' in prompt and 'within 0.03 m and 10 deg' in prompt


def monitor(steps=4, **kw):
    return deploy.TrialMonitor(settings(**kw), CONFIG, steps, START, PERIOD, {'a': 3, 'b': 7})


def report(m, robot, step, offset=0, skipped=False, gait=16, run=None):
    run = m.runs[robot] if run is None else run
    t = m.boundary(step) + offset * PERIOD
    return m.on_gait_cycle(robot, run, step, gait, offset, skipped, step == m.max_steps - 1,
                           t, t + 0.01)


def track(view, t, **poses):
    base = {'a': (10.0, 5.0, 0.0), 'b': (5.0, 10.0, 1.57), 'box': (125.0, 125.0, 0.0)}
    base.update(poses)
    for entity, (x, y, h) in base.items():
        view.add(entity, t, t + 0.005, x, y, h)


def test_the_schedule_and_the_worst_offset_between_the_robots():
    m = monitor()
    assert m.cycle_s == pytest.approx(0.725) and m.end_time == pytest.approx(START + 2.9)
    assert [m.begun(START + t) for t in (-0.1, 0.0, 0.724, 0.726, 5.0)] == [0, 1, 1, 2, 4]
    assert not report(m, 'a', 0, run=2)                   # another run of that bridge
    for step, (oa, ob) in enumerate([(0, 0), (3, 0), (1, 4), (0, 0)]):
        report(m, 'a', step, oa)
        report(m, 'b', step, ob)
    assert m.worst_offset() == 3 and m.finished_by_bridges()
    m.on_gait_cycle('b', 7, 2, 5, 40, True, False, m.boundary(2) + 1.0, m.boundary(2) + 1.0)
    assert m.worst_offset() == 3                         # a skipped cycle pairs with nothing
    assert m.skipped() == {'a': 0, 'b': 1}
    assert m.gaits('b', 4) == [16, 16, 0, 16]            # it stood through the skipped one
    assert m.gaits('a', 5) == [16, 16, 16, 16, 0]        # never reported: stood
    assert monitor().worst_offset() == -1


def test_contact_is_the_bumper_closed_at_some_time_in_the_cycle():
    m = monitor()
    m.on_bumper('a', False, START - 5.0)
    m.on_bumper('a', True, m.boundary(1) + 0.3)
    m.on_bumper('a', False, m.boundary(1) + 0.4)
    m.on_bumper('b', True, START - 1.0)                  # closed since before the start
    m.on_bumper('b', False, m.boundary(2) + 0.1)
    assert [m.contact('a', k) for k in (1, 2, 3)] == [False, True, False]
    assert [m.contact('b', k) for k in (1, 2, 3, 4)] == [True, True, True, False]


def test_rows_wait_for_a_pose_after_each_boundary():
    m = monitor(steps=2)
    view = deploy.TrackerView()
    track(view, START - 0.01)
    assert m.rows_ready(view, START + 0.001) == []       # no pose after the start yet
    track(view, START + 0.012)
    rows = m.rows_ready(view, START + 0.02)
    assert [k for k, *_ in rows] == [0] and rows[0][1]['a'] == (10.0, 5.0, 0.0)
    assert rows[0][1]['box'] == (125.0, 125.0)           # the box: x, y only
    for k in range(1, 120):
        track(view, START + 0.025 * k, a=(10.0 + 0.1 * k, 5.0, 0.0))
    rows = m.rows_ready(view, START + 3.0)
    assert [k for k, *_ in rows] == [1, 2] and m.rows_ready(view, START + 3.0) == []
    assert rows[0][1]['a'][0] == pytest.approx(10.0 + 0.1 * 29)   # the sample at 0.725 s
    assert rows[1][3] == {'a': False, 'b': False}


def test_a_trial_ends_on_silence_leaving_the_arena_or_a_late_gait_cycle():
    view = deploy.TrackerView()
    m = monitor(steps=10)
    track(view, START)
    for robot in 'ab':
        report(m, robot, 0)
    assert m.check(view, START + 0.1) is None
    reason, message = m.check(view, START + 0.6)
    assert reason == team_trial.END_TRACKER_SILENT
    assert 'tracker: no robot_a pose (silent for 0.60 s; tracker_timeout 0.5 s)' in message
    track(view, START + 0.7, box=(251.0, 125.0, 0.0))
    reason, message = m.check(view, START + 0.71)
    assert reason == team_trial.END_LEFT_ARENA
    assert message.startswith('box left the arena at (2.510, 1.250) m (tracked, gait cycle 1)')
    # gait cycle 1 is due at START + 0.725: its report may be link_timeout late, not more
    track(view, START + 2.2)
    report(m, 'a', 1)
    assert m.check(view, START + 0.725 + 1.49) is None
    reason, message = m.check(view, START + 0.725 + 1.52, {'b': 'disconnected'})
    assert reason == team_trial.END_LINK_LOST
    assert message == ('robot_b: its bridge reported no gait cycle 1 1.5 s after it was due '
                       '(link_timeout 1.5 s); its link_state: disconnected')


def test_the_measurement_and_the_record():
    m = monitor(steps=2, settle_time=0.3)
    view = deploy.TrackerView()
    for k in range(0, 160):
        t = START + 0.025 * k
        box = (125.0 + min(k, 60) * 0.25, 125.0 + min(k, 60) * 0.5, 0.0)   # still at 1.5 s
        track(view, t, box=box)
    for step in (0, 1):
        report(m, 'a', step, offset=1)
        report(m, 'b', step)
    m.rows_ready(view, START + 4.0)
    assert not m.over(START + 1.7) and m.over(START + 1.8)
    fitness, poses, stamp = m.measure(view, m.end_time)
    assert stamp >= m.end_time + 0.3 and poses['box'] == (140.0, 155.0)
    assert fitness == 15.0 * 30.0
    record = m.record(team_trial.END_MAX_STEPS, m.end_time, (fitness, poses, stamp), 900.0, 'ok')
    assert record.steps == 2 and len(record.rows) == 3 and record.times[-1] == stamp
    assert record.worst_offset_pulses == 1 and record.reality_gap == pytest.approx(-0.5)
    assert record.gaits == {'a': [16, 16], 'b': [16, 16]}
    assert record.contact == {'a': [False, False], 'b': [False, False]}
    early = m.record(team_trial.END_CANCELLED, START + 0.9, (0.0, poses, START + 1.2), 900.0,
                     'cancelled')
    assert early.steps == 2 and len(early.rows) == 3 and not early.success
    assert m.measure(view, START + 10.0) is None          # not captured yet
    assert m.measure(view, START + 10.0, final=True)[0] == fitness   # the latest pose
