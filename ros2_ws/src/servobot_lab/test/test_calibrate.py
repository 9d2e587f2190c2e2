"""Calibration's measurement logic (no ROS): cycle geometry, the steady cycles, tape-measure
endpoints, warnings, asymmetry, the in-process run, resuming, the CLI."""
import math
import subprocess
import sys

import numpy as np
import pytest
import yaml

from servobot_lab import calibrate
from servobot_lab import lab as lab_core
from servobot_sim import gait_tables, poses


def move(pose, distance, turn_deg):
    """servobot_sim's motion: half the turn, the distance, the other half."""
    x, y, h = pose
    t = math.radians(turn_deg)
    mid = h + t / 2
    return x + distance * math.cos(mid), y + distance * math.sin(mid), h + t


def test_cycle_motion_inverts_servobot_sims_motion():
    for start in ((0.0, 0.0, 0.0), (50.0, -20.0, 2.9), (3.0, 4.0, -3.1)):
        for distance, turn in ((10.0, 0.0), (5.0, 21.5), (7.5, -160.0)):
            d, t, lateral = poses.cycle_motion(start, move(start, distance, turn))
            assert d == pytest.approx(distance) and t == pytest.approx(turn)
            assert lateral == pytest.approx(0.0, abs=1e-9)
    d, t, lateral = poses.cycle_motion((0, 0, 0), (3.0, 1.0, 0.0))
    assert (d, t, lateral) == (3.0, 0.0, 1.0)


def test_the_first_cycle_is_dropped():
    poses = [(0.0, 0.0, 0.0)]
    for distance, turn in ((2.0, 1.0), (9.0, 5.0), (9.0, 5.0), (9.0, 5.0)):
        poses.append(move(poses[-1], distance, turn))
    samples = calibrate.steady_cycles(poses)
    assert len(samples) == 3
    for d, t, _ in samples:
        assert d == pytest.approx(9.0) and t == pytest.approx(5.0)


@pytest.mark.parametrize('steady, first', [((9.0, 5.0), (2.0, 1.0)), ((10.0, 0.0), (3.0, -2.0)),
                                           ((4.0, -22.0), (1.0, 3.0))])
def test_tape_measure_endpoints_recover_the_steady_cycle(steady, first):
    rest = (100.0, 50.0, 0.7)
    after_first = move(rest, *first)
    pose = move(after_first, *first)   # the second run starts from rest too
    for _ in range(4):
        pose = move(pose, *steady)
    d, t, lateral = calibrate.steady_from_endpoints(rest, after_first, pose, 5)
    assert d == pytest.approx(steady[0]) and t == pytest.approx(steady[1])
    assert lateral == pytest.approx(0.0, abs=1e-9)
    with pytest.raises(ValueError, match='cycles = 1 must be 2 or more'):
        calibrate.steady_from_endpoints(rest, after_first, pose, 1)


def rows(turns, sd=0.1):
    return [{'gait': g, 'distance': 5.0, 'turn': t, 'distance_sd': sd, 'turn_sd': sd,
             'cycles': 12} for g, t in turns.items()]


def ideal_turns():
    return {g: 2.0 * (16 - g) for g in range(1, 32)}


def test_a_well_ordered_table_has_no_warnings():
    assert calibrate.check_table(rows(ideal_turns())) == []
    report = calibrate.asymmetry(rows(ideal_turns()))
    assert report['straight'] == 0.0 and report['mean'] == 0.0 and report['ratio'] == 1.0
    assert calibrate.asymmetry_advice(report) == []


def test_wrong_signs_and_disorder_are_warned():
    turns = ideal_turns()
    turns[15] = -0.5      # a left turn that turns right
    turns[20] = -12.0     # sharper than 21 (-10), 22 (-12): not monotone
    warnings = calibrate.check_table(rows(turns))
    assert any('gait 15 is a left turn but turns -0.50' in w for w in warnings)
    assert any('gait 21 is a sharper right turn than gait 20 but turns less' in w
               for w in warnings)
    close = ideal_turns()
    close[21] = -7.9   # 0.1 deg gentler than gait 20
    assert calibrate.check_table(rows(close, sd=3.0)) == []   # within the gaits' spread
    assert calibrate.check_table(rows(close, sd=0.01)) != []
    still = calibrate.GaitResult(0, samples=[(0.5, 1.0, 0.0)] * 3)
    assert any('stand-still drifts' in w for w in calibrate.check_table([], still))


def test_asymmetry_points_at_trims_and_polarity():
    drifting = {g: t - 3.0 for g, t in ideal_turns().items()}
    advice = calibrate.asymmetry_advice(calibrate.asymmetry(rows(drifting)))
    assert any('gait 16 (straight) turns -3.00' in a and 'trims' in a for a in advice)
    reversed_left = {g: (-t if g < 16 else t) for g, t in ideal_turns().items()}
    advice = calibrate.asymmetry_advice(calibrate.asymmetry(rows(reversed_left)))
    assert any('every left turn turns right' in a and 'polarity' in a for a in advice)
    lopsided = {g: (3 * t if g < 16 else t) for g, t in ideal_turns().items()}
    report = calibrate.asymmetry(rows(lopsided))
    assert report['ratio'] == pytest.approx(3.0)
    assert any('left turns stronger' in a for a in calibrate.asymmetry_advice(report))


@pytest.fixture(scope='module')
def quick():
    """Gaits 0, 1, 16, 31 of lab robot b, in-process."""
    return calibrate.calibrate_lab('b', repetitions=2, cycles=4, gaits=(0, 1, 16, 31))


def test_in_process_calibration_recovers_the_labs_own_motion(quick):
    # the lab's motion measured directly, leg model only, steady cycles from a settled start
    from servobot_bridge import frames
    from servobot_lab import leg_model
    table = frames.load_gait_table()
    lab = lab_core.Lab()
    params = lab.robot('b').legs.params
    for gait in (1, 16, 31):
        model = leg_model.LegModel(params, rest=table.stand_still)
        poses = model.walk(list(table.cycle(gait)) * 12, 0.025)
        ends = np.vstack([[0, 0, 0], poses[28::29]])
        direct = np.array(calibrate.steady_cycles(ends[1:], drop=0))
        s = quick.results[gait].stats()
        assert s.distance == pytest.approx(direct[:, 0].mean(), abs=3 * s.distance_sd + 0.05)
        assert s.turn == pytest.approx(direct[:, 1].mean(), abs=3 * s.turn_sd + 0.1)
        assert s.lateral == pytest.approx(direct[:, 2].mean(), abs=3 * s.lateral_sd + 0.05)
        first = quick.results[gait].first_stats()     # from rest: the walk's first cycle
        assert first.turn == pytest.approx(calibrate.steady_cycles(ends, drop=0)[0][1],
                                           abs=3 * s.turn_sd + 0.3)
    s = quick.results[0].stats()
    assert (s.distance, s.turn, s.lateral) == (0.0, 0.0, 0.0)
    assert quick.results[16].cycles == 2 * 3
    assert len(quick.results[16].first) == 2
    # transitions by the node design: into each measured gait from the node gaits
    assert set(quick.transitions) == {(p, q) for q in (0, 1, 16, 31)
                                      for p in calibrate.TRANSITION_NODES if p != q}


def test_a_partial_calibration_writes_no_table(quick):
    with pytest.raises(ValueError, match='needs all 31 gaits; not measured'):
        quick.table()


class Flaky(calibrate.Source):
    """Fails on its n-th run (an interrupted calibration)."""

    name = 'flaky'

    def __init__(self, fail_at):
        self.runs = 0
        self.fail_at = fail_at

    def run(self, gait, cycles):
        self.runs += 1
        if self.runs == self.fail_at:
            raise RuntimeError('the tracker went silent')
        return (float(gait), 2.0, 0.0), [(float(gait), 1.0, 0.0)] * (cycles - 1)

    def poses(self, sequence):
        raise AssertionError('form paper runs no sequence')


def test_an_interrupted_calibration_resumes_without_measuring_again(tmp_path):
    saved = calibrate.Progress(tmp_path / 'table.yaml', {'robot': 'a', 'gaits': [0, 1, 2]})
    with pytest.raises(RuntimeError, match='went silent'):
        calibrate.run_calibration(Flaky(fail_at=5), 'a', (0, 1, 2), 2, 3, on_gait=saved.save,
                                  form='paper')
    assert sorted(saved.samples) == [0, 1]
    again = calibrate.Progress(tmp_path / 'table.yaml', {'robot': 'a', 'gaits': [0, 1, 2]})
    done = again.load()
    source = Flaky(fail_at=0)
    result = calibrate.run_calibration(source, 'a', (0, 1, 2), 2, 3, done=done,
                                       on_gait=again.save, form='paper')
    assert source.runs == 2                      # only gait 2's two repetitions ran
    assert result.results[1].stats().distance == 1.0
    assert result.results[1].first_stats().turn == 2.0   # the first cycles were kept too
    other = calibrate.Progress(tmp_path / 'table.yaml', {'robot': 'b'})
    with pytest.raises(ValueError, match='holds a calibration with other settings'):
        other.load()
    again.remove()
    assert calibrate.Progress(tmp_path / 'table.yaml', {}).load() == {}


def run_cli(*args, cwd=None):
    return subprocess.run([sys.executable, '-m', 'servobot_lab.calibrate_cli', *args],
                          capture_output=True, text=True, timeout=120, cwd=cwd)


@pytest.mark.parametrize('args, message', [
    (['--gaits', '1..40'], '--gaits = 32 is out of range 0..31'),
    (['--gaits', '16', '--speeds', '0..4'], '--speeds = 4 is out of range 0..3'),
    (['--gaits', '16', '--speeds', '0,0'], "--speeds = '0,0' must list distinct"),
    (['--gaits', '16', '--speeds', 'x'], "--speeds = 'x' must be speed levels"),
    (['--gaits', 'some'], "--gaits = 'some' must be indices 0..31"),
    (['--gaits', '16', '--repetitions', '0'], '--repetitions = 0 is out of range 1..50'),
    (['--gaits', '16', '--cycles', '1'], '--cycles = 1 is out of range 2..31'),
    (['--gaits', '16', '--start', '1,2'], "--start = '1,2' must be X,Y,HEADING"),
    (['--gaits', '16', '--start', '1.25,1.25,0'], 'robot a at (125, 125) would be inside the '
                                                  'box'),
    (['--gaits', '16', '--timeout', 'nan'], '--timeout = nan must be a number of seconds > 0'),
    (['--gaits', '16', '--start', '9,9,0'], "--start = '9,9,0': x = 9 m is outside the lab's "
                                            'arena 0..2.5 m'),
    (['--gaits', '16', '--start', '0.5,-0.1,0'], "--start = '0.5,-0.1,0': y = -0.1 m is "
                                                 "outside the lab's arena 0..2.5 m"),
    (['--gaits', '16', '--lab'], '--in-process runs its own lab: it cannot use --lab'),
    (['--gaits', '16', '--pose-topic', 'p'], '--in-process runs its own lab: it cannot use '
                                             '--pose-topic'),
    (['--gaits', '16', '--gait-topic', 'g'], 'it cannot use --gait-topic'),
    (['--gaits', '16', '--frame-topic', 'f'], 'it cannot use --frame-topic'),
    (['--gaits', '16', '--timeout', '30'], 'it cannot use --timeout'),
    (['--gaits', '16', '-o', 'missing/table.yaml'],
     "--output = 'missing/table.yaml': missing is not a folder"),
    (['--gaits', '16', '-o', '.'], "--output = '.' is a folder"),
    (['--gaits', '16', '--check', 'missing.yaml'], "--check = 'missing.yaml': "),
    (['--gaits', '16', '--speeds', '0..1', '--check', 'servobot'],
     "--check = 'servobot' has no speed axis"),
])
def test_bad_options_exit_2_with_one_line(tmp_path, args, message):
    proc = run_cli('--in-process', *args, cwd=tmp_path)
    assert proc.returncode == 2, proc.stdout + proc.stderr
    assert message in proc.stderr and 'Traceback' not in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1


def test_cli_in_process_writes_a_table_servobot_sim_loads(tmp_path):
    out = tmp_path / 'mine.yaml'
    proc = run_cli('--in-process', '--robot', 'b', '--repetitions', '1', '--cycles', '3',
                   '-o', str(out), cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert 'gait 31:' in proc.stdout and f'wrote {out}' in proc.stdout
    table = gait_tables.load_gait_table(out)
    doc = yaml.safe_load(out.read_text())
    assert doc['calibration']['robot'] == 'b' and doc['calibration']['deviation_seed'] == 2
    assert all(row['cycles'] == 2 for row in doc['gaits'])
    assert table.turn[1] > 0 > table.turn[31]
    assert '# Command: calibrate --in-process --robot b' in out.read_text()
    assert not (tmp_path / 'mine.yaml.partial.yaml').exists()


def test_a_drift_check_compares_a_few_gaits_with_the_table_and_writes_none(tmp_path):
    # robot a of the in-process lab is the robot servobot was measured on; robot b is not
    proc = run_cli('--in-process', '--gaits', '1,16,31', '--check', 'servobot', cwd=tmp_path)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert 'no drift from servobot' in proc.stdout and 'transition ' not in proc.stdout
    assert list(tmp_path.iterdir()) == []
    proc = run_cli('--in-process', '--robot', 'b', '--gaits', '1,16,31', '--check', 'servobot',
                   cwd=tmp_path)
    assert proc.returncode == 1, proc.stdout + proc.stderr
    assert 'DRIFTED' in proc.stdout and 'calibrate the robot again' in proc.stdout
    # one gait moved in a copy of the table: that gait drifts, the others do not
    data = gait_tables.load_gait_table('servobot').to_dict()
    data['gaits'][15]['distance'] += 1.0
    moved = tmp_path / 'moved.yaml'
    moved.write_text(yaml.safe_dump(data))
    proc = run_cli('--in-process', '--gaits', '1,16,31', '--check', str(moved), cwd=tmp_path)
    assert proc.returncode == 1
    assert f'calibrate: gaits 16 drifted from {moved}' in proc.stdout
    assert [line.split()[1] for line in proc.stdout.splitlines() if 'DRIFTED' in line] == ['16']


def test_calibrate_over_ros_refuses_what_cannot_work(tmp_path):
    proc = run_cli('--manual', '--lab', cwd=tmp_path)
    assert proc.returncode == 2 and '--manual reads a tape measure' in proc.stderr
    for flag, value in (('--pose-topic', 'p'), ('--frame-topic', 'f'), ('--lab', None)):
        proc = run_cli('--fast', flag, *([value] if value else []), cwd=tmp_path)
        assert proc.returncode == 2, proc.stdout + proc.stderr
        assert f"--fast runs gaits through the lab's lab/run_gaits service: it cannot use " \
               f'{flag}' in proc.stderr and len(proc.stderr.strip().splitlines()) == 1
    proc = run_cli('--gaits', '16', '--timeout', '1.5', cwd=tmp_path)   # no bridge anywhere
    assert proc.returncode == 2, proc.stdout + proc.stderr
    assert 'timed out after 1.5 s waiting for activation frames on activation_frame (is ' \
           'stamp_bridge running' in proc.stderr and 'Traceback' not in proc.stderr
    proc = run_cli('--help')
    assert proc.returncode == 0 and '--pose-topic' in proc.stdout


def test_tracker_poses_are_interpolated_at_the_boundaries():
    from servobot_lab.calibrate_sources import interpolate
    samples = [(0.0, 0.0, 0.0, 3.1), (0.1, 1.0, 2.0, -3.1)]   # heading across +-pi
    x, y, h = interpolate(samples, 0.05)
    assert (x, y) == pytest.approx((0.5, 1.0))
    assert poses.wrap_angle(h) == pytest.approx(math.pi, abs=1e-3)
    with pytest.raises(RuntimeError, match='no tracker pose around'):
        interpolate(samples, 0.2)
    with pytest.raises(RuntimeError, match='the tracker was silent for 1.00 s'):
        interpolate([(0.0, 0, 0, 0), (1.0, 1, 1, 0)], 0.5)


class TypedNode:
    """calibrate_node.ManualSource's view of the node: prompts answered from a list, runs
    that only count."""

    def __init__(self, answers):
        self.answers = list(answers)
        self.runs = []

    def prompt(self, text):
        return self.answers.pop(0)

    def run_gait_command(self, gait, cycles):
        self.runs.append((gait, cycles))

    def run_gait_sequence(self, sequence):
        self.runs.append(tuple(sequence))

    def wait_idle(self):
        pass


def test_tape_measure_prompts_give_one_steady_sample_per_repetition():
    from servobot_lab.calibrate_sources import ManualSource
    rest = (100.0, 50.0, 0.0)
    first = move(rest, 3.0, 2.0)
    after = first
    for step in [(3.0, 2.0)] + [(9.0, 5.0)] * 3:
        after = move(after, *step)

    def typed(pose):
        return f'{pose[0]:.6f}, {pose[1]:.6f}, {math.degrees(pose[2]):.6f}'
    node = TypedNode(['here', typed(rest), typed(first), '1,2', typed(after)])
    source = ManualSource(node)
    assert source.per_repetition
    first_cycle, ((d, t, _),) = source.run(16, 4)
    assert node.runs == [(16, 1), (16, 4)]
    assert d == pytest.approx(9.0, abs=1e-4) and t == pytest.approx(5.0, abs=1e-4)
    assert first_cycle[:2] == pytest.approx((3.0, 2.0), abs=1e-4)
    assert node.answers == []   # the bad answers were asked again, not taken


def test_tape_measure_transitions_take_the_lead_out_of_a_second_run():
    """Gait 8 after two cycles of gait 1: the lead's run from the mark, then the lead with
    gait 8's cycle from the same mark; the difference is gait 8's first cycle after gait 1.
    A second transition after the same lead reads the lead only once."""
    from servobot_lab.calibrate_sources import ManualSource
    rest = (100.0, 50.0, 0.3)
    lead = move(move(rest, 4.0, 20.0), 4.5, 19.0)
    after_8 = move(lead, 6.0, 9.0)
    after_16 = move(lead, 10.0, -6.0)

    def typed(pose):
        return f'{pose[0]:.6f}, {pose[1]:.6f}, {math.degrees(pose[2]):.6f}'
    node = TypedNode([typed(rest), typed(lead), typed(rest), typed(after_8), typed(rest),
                      typed(after_16)])
    source = ManualSource(node)
    got = source.run_sequence([(1, 2), (8, 1), (1, 2), (16, 1)], [2, 5])
    assert node.runs == [((1, 2),), ((1, 2), (8, 1)), ((1, 2), (16, 1))]
    assert got[0][:2] == pytest.approx((6.0, 9.0), abs=1e-4)
    assert got[1][:2] == pytest.approx((10.0, -6.0), abs=1e-4)
    assert node.answers == []


class ModelSource(calibrate.Source):
    """A robot whose motion is a known gait table: servobot_sim's model walks it, alone in the
    open, from rest at every placement."""

    name = 'model'

    def __init__(self, table):
        from servobot_sim import arena_config
        self.table = table
        self.config = arena_config.ArenaConfig(
            **arena_config.preset_options('classic'), arena_size=10_000.0,
            box_start=(9_000.0, 9_000.0), start_a=(5_000.0, 5_000.0, 0.0))

    def poses(self, sequence):
        from servobot_sim.model import ArenaModel
        model = ArenaModel(self.config, self.table, stage=1, present=('a',))
        out = [(model.a.x, model.a.y, model.a.heading)]
        for gait in calibrate.expand(sequence):
            model.step({'a': gait})
            out.append((model.a.x, model.a.y, model.a.heading))
        return out


def test_calibrate_recovers_every_term_of_a_known_robot():
    from servobot_testing.tables import full_table
    truth = full_table(gait_tables.load_gait_table('ideal'), seed=9, spread=False)
    cal = calibrate.run_calibration(ModelSource(truth), 'a', repetitions=2, cycles=4)
    table = gait_tables.GaitTable.from_dict(cal.table())
    assert table.terms == gait_tables.TERMS
    tol = 2 * 10 ** -calibrate.DECIMALS
    for name in ('distance', 'turn', 'lateral'):
        assert getattr(table, name) == pytest.approx(getattr(truth, name), abs=tol), name
    assert table.first == pytest.approx(truth.first, abs=tol)
    assert set(table.transitions) == set(truth.transitions)   # the node design, and the settle
    for pair, t in truth.transitions.items():
        got = table.transitions[pair]
        assert (got.distance, got.turn, got.lateral) == pytest.approx(
            (t.distance, t.turn, t.lateral), abs=tol), pair
    assert table.transition_deltas() == pytest.approx(truth.transition_deltas(), abs=tol)
    paper = gait_tables.GaitTable.from_dict(
        calibrate.run_calibration(ModelSource(truth), 'a', repetitions=1, cycles=3,
                                  form='paper').table())
    assert paper.terms == () and paper.distance == pytest.approx(truth.distance, abs=tol)


def test_the_transition_designs_and_their_robot_time():
    nodes = calibrate.transition_runs('nodes', calibrate.GAITS)
    pairs = [pair for _, measured in nodes for _, pair in measured]
    assert len(pairs) == len(set(pairs)) == 32 * 5 - 5     # a node gait is not after itself
    for sequence, measured in nodes:
        cycles = calibrate.expand(sequence)
        for k, (before, after) in measured:
            assert cycles[k] == after and cycles[k - 2:k] == [before, before]
    assert len(calibrate.transition_runs('pairs', calibrate.GAITS)) == 16 + 31 * 15  # 31, 30 each
    assert calibrate.transition_runs('none', calibrate.GAITS) == []
    n, placements, minutes = calibrate.robot_time(calibrate.GAITS, 3, 5, 'nodes')
    assert n == 32 * 3 * 5 + 155 * 3 and placements == 32 * 3 + len(nodes)
    assert minutes == pytest.approx(n * 0.725 / 60)
    with pytest.raises(ValueError, match="transitions = 'some' must be one of nodes, pairs"):
        calibrate.transition_runs('some', (1,))


def test_calibrate_on_hardware_loads_neither_the_lab_nor_numba():
    """The tracker and --manual modes import the command, the node and the logic only: the lab
    (its leg model's numba kernel) is loaded by the lab paths, and no node imports another."""
    code = ('import sys\n'
            'import servobot_lab.calibrate_cli, servobot_lab.calibrate_node\n'
            "print(sorted(m for m in ('numba', 'servobot_lab.lab', 'servobot_lab.leg_model', "
            "'servobot_lab.lab_node') if m in sys.modules))\n")
    proc = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == '[]'


def test_the_command_is_calibrate_cli_not_the_logic_module():
    proc = subprocess.run([sys.executable, '-m', 'servobot_lab.calibrate', '--help'],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and 'python -m servobot_lab.calibrate_cli' in proc.stderr
