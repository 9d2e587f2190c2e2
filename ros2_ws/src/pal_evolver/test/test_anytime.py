"""Anytime learning's pure parts, no ROS: the schedule, the bias rule, the gait-table estimator,
the robot test log, and whole runs with the in-process lab robots (resume, pause, replay)."""
import csv
import dataclasses
import json
import math
import pathlib
import shutil
import types

import numpy as np
import pytest

from pal_evolver import anytime, config, gait_estimate
from pal_evolver import evaluator as evaluator_mod
from pal_evolver.errors import RunError
from pal_evolver.evaluator import make_evaluator, resolve_model
from pal_evolver.evolution import Evolution
from pal_evolver.robots import RobotsUnavailableError
from pal_evolver.run_files import read_csv
from servobot_lab import lab_robots
from servobot_sim import arena_config, gait_tables, genes, team_io, team_trial

# a team evolved on the ideal table: 15,625 there, deterministically, and fragile under noise
TEAM = team_io.load_team_yaml(pathlib.Path(__file__).resolve().parents[2] / 'servobot_sim' /
                              'test' / 'data' / 'team_ideal_seed3.yaml')


def small(**over):
    cfg = config.default_config()
    cfg.update({'population_size': 8, 'stage1.generations': 4, 'stage2.generations': 12,
                'pal.period': 2, 'output.checkpoint_every': 100, 'anytime.robots': 'lab',
                'anytime.every': 2, 'anytime.stage1_every': 2, 'anytime.extra_teams': 1})
    cfg.update(over)
    return config.validate(cfg)


class Counting:
    """LabRobots that count the trials they really ran, and can fail from a given call on."""

    def __init__(self, fail_from=None, error=RobotsUnavailableError):
        self.inner = lab_robots.LabRobots((3, 4))
        self.calls = 0
        self.fail_from, self.error = fail_from, error

    def run_team(self, genes_a, genes_b, max_steps, key):
        if self.fail_from is not None and self.calls >= self.fail_from:
            raise self.error('lab/run_team: link_lost (the test pulled the plug)')
        self.calls += 1
        return self.inner.run_team(genes_a, genes_b, max_steps, key)


# --- schedule, bias rule

def test_the_schedule_tests_every_m_punctuated_periods_and_stage1_for_the_model_update():
    cfg = small(**{'pal.period': 5, 'anytime.every': 3, 'anytime.stage1_every': 4})
    assert [g for g in range(40) if anytime.test_due(cfg, 2, g)] == [15, 30]
    assert [g for g in range(13) if anytime.test_due(cfg, 1, g)] == [0, 4, 8, 12]
    bias = dict(cfg, **{'anytime.update': 'bias'})
    assert not any(anytime.test_due(bias, 1, g) for g in range(13))   # no team fitness there
    off = dict(cfg, **{'anytime.robots': 'off'})
    assert not any(anytime.test_due(off, s, g) for s in (1, 2) for g in range(40))


def test_the_bias_factor_is_measured_over_predicted_kept_within_its_limit():
    eps = 156.25
    assert anytime.bias_factor(0.0, 0.0, eps, 10.0) == 1.0
    assert anytime.bias_factor(7000.0, 14000.0, eps, 10.0) == pytest.approx(
        (7000 + eps) / (14000 + eps))
    assert anytime.bias_factor(0.0, 15625.0, eps, 10.0) == pytest.approx(0.1)
    assert anytime.bias_factor(15625.0, 0.0, eps, 10.0) == pytest.approx(10.0)
    assert anytime.bias_factor(50.0, 0.0, eps, 10.0) < 1.5    # noise-level fitness barely moves


def _genes(rng, n):
    out = np.zeros((n, 2, 9, 2), np.uint8)
    out[..., 0] = rng.integers(0, 32, (n, 2, 9))
    out[..., 1] = rng.integers(0, 32, (n, 2, 9))
    return out


def test_bias_shares_split_a_tested_team_and_fade_with_hamming_distance():
    rng = np.random.default_rng(1)
    ga, gb = _genes(rng, 1)[0], _genes(rng, 1)[0]
    memory = anytime.BiasMemory(halving_bits=4.0)
    memory.add(ga, gb, 0.25)
    share_a, share_b = memory.member('a', ga)[0], memory.member('b', gb)[0]
    assert share_a == pytest.approx(0.5) and share_a * share_b == pytest.approx(0.25)
    from pal_evolver import cga
    bits = cga.encode(ga[None])
    near = bits.copy()
    near[0, :4] ^= 1                                     # 4 bits away: half the log-bias
    assert memory.member('a', cga.decode(near))[0] == pytest.approx(0.25 ** 0.25)
    far = _genes(rng, 20)
    assert np.all(np.abs(memory.member('a', far) - 1.0) < 0.02)


def test_the_biased_evaluator_moves_a_tested_team_to_its_measured_fitness(fake_evaluator):
    rng = np.random.default_rng(2)
    pop_a, pop_b = _genes(rng, 6), _genes(rng, 6)
    raw = fake_evaluator.evaluate_team(pop_a, pop_b)
    memory = anytime.BiasMemory(8.0)
    biased = anytime.BiasedEvaluator(fake_evaluator, memory)
    assert np.array_equal(biased.evaluate_team(pop_a, pop_b), raw)      # nothing tested yet
    measured = raw[2] * 0.3
    memory.add(pop_a[2], pop_b[2], 0.3)
    idx = np.arange(6)
    out = biased.evaluate_team(pop_a, pop_b, idx, idx)
    assert out[2] == pytest.approx(measured)
    assert np.array_equal(biased.evaluate_solo(pop_a), fake_evaluator.evaluate_solo(pop_a))


# --- the estimator

def _table(distance, turn, sd=(0.1, 0.5), cycles=12):
    rows = [{'gait': g, 'distance': float(d), 'turn': float(t), 'distance_sd': sd[0],
             'turn_sd': sd[1], 'cycles': cycles}
            for g, (d, t) in enumerate(zip(distance, turn), 1)]
    return gait_tables.GaitTable.from_dict({'gaits': rows})


def test_the_estimate_finds_a_robot_and_shrinks_rarely_seen_gaits_to_the_corrected_prior():
    prior = gait_tables.load_gait_table('ideal')
    rng = np.random.default_rng(3)
    true_d = 2.0 * prior.distance[1:] - 0.5          # a longer stride, and an offset
    true_t = 0.6 * prior.turn[1:] + 2.0              # weaker turns, and a trim's turn
    truth = _table(true_d, true_t)
    seen = [3, 9, 14, 16, 20, 27]
    obs = [(g, truth.distance[g] + rng.normal(0, 0.1), truth.turn[g] + rng.normal(0, 0.5))
           for g in seen for _ in range(40)]
    spread = _table(prior.distance[1:], prior.turn[1:])
    table, summary = gait_estimate.estimate_table(prior, spread, obs)
    for g in seen:
        assert abs(table.distance[g] - truth.distance[g]) < 0.1
        assert abs(table.turn[g] - truth.turn[g]) < 0.4
    assert summary['distance_scale'] == pytest.approx(2.0, abs=0.1)
    assert summary['turn_scale'] == pytest.approx(0.6, abs=0.05)
    unseen = [g for g in range(1, 32) if g not in seen]
    err_prior = np.abs(prior.turn[unseen] - truth.turn[unseen]).mean()
    err_est = np.abs(table.turn[unseen] - truth.turn[unseen]).mean()
    assert err_est < 0.2 * err_prior                  # the shared correction carries over
    assert table.cycles[3] == 40 and table.cycles[1] is None
    # the spread pools the calibration's (11 df of 0.1) with the observed
    assert 0.07 < table.distance_sd[3] < 0.13


def test_no_observations_leave_the_prior_and_one_cycle_barely_moves_it():
    prior = gait_tables.load_gait_table('servobot')
    table, _ = gait_estimate.estimate_table(prior, prior, [])
    assert np.allclose(table.distance, prior.distance, atol=1e-6)
    assert np.allclose(table.turn, prior.turn, atol=1e-6)
    one, _ = gait_estimate.estimate_table(prior, prior, [(16, prior.distance[16] + 3.0,
                                                          prior.turn[16])])
    assert abs(one.distance[16] - prior.distance[16]) < 3.0
    with pytest.raises(ValueError, match='spread'):
        gait_estimate.estimate_table(prior, gait_tables.load_gait_table('ideal'), [])


def _walks(truth, n_trials, steps, rng, noise=1.0, speeds=False):
    """Robot trials of robot A alone in the open, walking random gait runs on `truth` with its
    execution noise: poses per cycle, as a tracker reports them; speeds: gait codes at every
    speed level."""
    from servobot_sim.model import ArenaModel
    options = dict(arena_config.preset_options('classic'), execution_noise=noise)
    config = arena_config.ArenaConfig(**options, arena_size=100_000.0,
                                      box_start=(90_000.0, 90_000.0),
                                      start_a=(50_000.0, 50_000.0, 0.0),
                                      start_b=(10_000.0, 10_000.0, 0.0), max_steps=steps)
    trials = []
    for i in range(n_trials):
        model = ArenaModel(config, truth, stage=1, present=('a',), noise_key=(5, 1, 0, i))
        gaits = []
        while len(gaits) < steps:
            gait = int(rng.integers(0, 32))
            if speeds:
                gait = genes.gait_code(gait, int(rng.integers(0, genes.SPEED_LEVELS)))
            gaits += [gait] * int(rng.integers(1, 5))
        gaits = gaits[:steps]
        rows = [{'a': (model.a.x, model.a.y, model.a.heading), 'b': (10_000.0, 10_000.0, 0.0),
                 'box': (90_000.0, 90_000.0)}]
        for g in gaits:
            model.step({'a': g})
            rows.append({'a': (model.a.x, model.a.y, model.a.heading),
                         'b': (10_000.0, 10_000.0, 0.0), 'box': (90_000.0, 90_000.0)})
        trials.append(team_trial.TeamTrial(team_trial.END_MAX_STEPS, fitness=0.0, steps=steps,
                                           rows=rows, gaits={'a': gaits, 'b': [0] * steps},
                                           contact={'a': [False] * steps,
                                                    'b': [False] * steps}))
    return trials


def test_the_estimate_fits_every_term_from_robot_trials():
    """A robot whose lateral drift, first cycles and transitions differ from its prior's: the
    fit moves each term toward the robot; a two-column prior ignores the records."""
    from servobot_testing.tables import full_table
    ideal = gait_tables.load_gait_table('ideal')
    truth = full_table(ideal, seed=21)
    prior = full_table(ideal, seed=22)           # the same two columns, other terms
    rng = np.random.default_rng(4)
    arena = arena_config.ArenaConfig()
    records = []
    for trial in _walks(truth, 40, 60, rng):
        records += gait_estimate.cycle_records(trial, 'a', arena)
    kinds = {('steady' if p == g else 'first' if p == 0 else 'after') for p, g, *_ in records}
    assert kinds == {'steady', 'first', 'after'}
    table, summary = gait_estimate.estimate_table(prior, prior, [], records=records)
    assert table.terms == gait_tables.TERMS and summary['transition_cycles'] > 100

    def error(t, name):
        return float(np.abs(getattr(t, name)[1:] - getattr(truth, name)[1:]).mean())
    assert error(table, 'lateral') < 0.3 * error(prior, 'lateral')
    assert error(table, 'distance') < 0.05 and error(table, 'turn') < 0.3
    first_err = np.abs(table.first[1:] - truth.first[1:]).mean(axis=0)
    prior_first_err = np.abs(prior.first[1:] - truth.first[1:]).mean(axis=0)
    assert (first_err < 0.6 * prior_first_err).all(), (first_err, prior_first_err)
    deltas = table.transition_deltas()[1:]
    assert np.abs(deltas - truth.transition_deltas()[1:]).mean() < \
        0.6 * np.abs(prior.transition_deltas()[1:] - truth.transition_deltas()[1:]).mean()
    # a prior of two columns: today's estimator, from the observations alone
    two = prior.with_terms()
    observations = [(g, d, t) for p, g, d, t, _ in records if p != 0 and g != 0]
    plain, _ = gait_estimate.estimate_table(two, prior, observations, records=records)
    again, _ = gait_estimate.estimate_table(two, prior, observations)
    assert plain == again and plain.terms == ()


def _changed_level(table, speed, scale, turn):
    """`table` with speed level `speed`'s distances times `scale` and `turn` degrees added."""
    data = table.to_dict()
    for row in data['speeds'][speed - 1]['gaits']:
        row['distance'] = row['distance'] * scale
        row['turn'] = min(180.0, max(-180.0, row['turn'] + turn))
        if 'first_distance' in row:
            row['first_distance'] = row['first_distance'] * scale
    return gait_tables.GaitTable.from_dict(data, source='truth')


def test_a_speed_table_update_recovers_a_change_at_one_speed_level():
    """Speed level 2 of the robot walks 40 % farther and turns 4 degrees more left than its
    prior says: that level's rows move to it, the other levels stay, and the speed-0 rows are
    exactly the estimate of a table without the axis from the speed-0 cycles."""
    from servobot_testing.tables import with_speeds
    prior = with_speeds(gait_tables.load_gait_table('servobot'), seed=5)
    truth = _changed_level(prior, 2, 1.4, 4.0)
    arena = arena_config.ArenaConfig()
    observations = []
    for trial in _walks(truth, 60, 60, np.random.default_rng(6), speeds=True):
        observations += gait_estimate.cycle_observations(trial, 'a', arena)
    assert max(g for g, *_ in observations) >= 2 * 32     # codes of speed levels 2, 3
    table, summary = gait_estimate.estimate_table(prior, prior, observations)
    assert table.has_speed and table.terms == ()
    level, true_level, prior_level = table.speeds[1], truth.speeds[1], prior.speeds[1]
    seen = [g for g in range(1, 32) if level.cycles[g]]
    assert len(seen) >= 20
    for name in ('distance', 'turn'):
        err = np.abs(getattr(level, name)[1:] - getattr(true_level, name)[1:]).mean()
        err_prior = np.abs(getattr(prior_level, name)[1:] - getattr(true_level, name)[1:]).mean()
        assert err < 0.2 * err_prior, (name, err, err_prior)
    assert summary['speed2_distance_scale'] == pytest.approx(1.4, abs=0.1)
    assert summary['speed1_distance_scale'] == pytest.approx(1.0, abs=0.05)
    assert np.abs(table.speeds[0].distance - prior.speeds[0].distance).max() < 0.1
    # each level is the estimate of a table without the axis, from the cycles run at it
    for speed in range(genes.SPEED_LEVELS):
        at = [(genes.gait_turn(g), d, t) for g, d, t in observations
              if genes.gait_speed(g) == speed]
        alone, _ = gait_estimate.estimate_table(prior.at_speed(speed).without_speeds(),
                                                prior.at_speed(speed).without_speeds(), at)
        got = table.at_speed(speed)
        for name in ('distance', 'turn', 'distance_sd', 'turn_sd'):
            assert np.array_equal(getattr(got, name), getattr(alone, name)), (speed, name)
    with pytest.raises(ValueError, match=r'gait 80: gaits are 1\.\.31 \(a gait at a speed '
                                         r'level: the table has no speed axis\)'):
        gait_estimate.estimate_table(prior.without_speeds(), prior, [(80, 1.0, 0.0)])
    with pytest.raises(ValueError, match=r'gaits are codes 0\.\.127'):
        gait_estimate.estimate_terms(prior, prior, [(0, 64, 1.0, 0.0, 0.0)])


def test_a_speed_table_with_terms_fits_each_level_and_the_transitions():
    """The same change at level 2 of a table with every term: level 2's steady rows and first
    cycles move to it; the transitions (measured at speed 0, applied at every level) are
    fitted from the cycles after a change of turn at any level."""
    from servobot_testing.tables import full_table, with_speeds
    ideal = gait_tables.load_gait_table('ideal')
    prior = with_speeds(full_table(ideal, seed=22), seed=5, full=True)
    truth = _changed_level(prior, 2, 1.4, 4.0)
    arena = arena_config.ArenaConfig()
    records = []
    for trial in _walks(truth, 60, 60, np.random.default_rng(7), speeds=True):
        records += gait_estimate.cycle_records(trial, 'a', arena)
    table, summary = gait_estimate.estimate_table(prior, prior, [], records=records)
    assert table.has_speed and table.terms == gait_tables.TERMS
    assert summary['transition_cycles'] > 100 and summary['speed_change_cycles'] > 0
    level, true_level, prior_level = table.speeds[1], truth.speeds[1], prior.speeds[1]
    for name in ('distance', 'turn'):
        err = np.abs(getattr(level, name)[1:] - getattr(true_level, name)[1:]).mean()
        err_prior = np.abs(getattr(prior_level, name)[1:] - getattr(true_level, name)[1:]).mean()
        assert err < 0.2 * err_prior, (name, err, err_prior)
    first_err = np.abs(level.first[1:, 0] - true_level.first[1:, 0]).mean()
    assert first_err < 0.5 * np.abs(prior_level.first[1:, 0] - true_level.first[1:, 0]).mean()
    assert all(t.first is not None and t.has_lateral for t in table.speeds)
    assert set(table.transitions) >= set(prior.transitions)


def _trial(steps, end=team_trial.END_MAX_STEPS, contact_at=(), near_at=()):
    """A straight walk of 10 units per cycle for A (gait 16) and B (gait 20), far apart."""
    a = np.array([[10.0 + 10 * k, 50.0, 0.0] for k in range(steps + 1)])
    b = np.array([[10.0 + 10 * k, 150.0, 0.0] for k in range(steps + 1)])
    for k in near_at:
        b[k] = a[k] + [3.0, 0.0, 0.0]
    contact = tuple(k in contact_at for k in range(steps))
    rows = [{'a': tuple(a[k]), 'b': tuple(b[k]), 'box': (0.0, 0.0)} for k in range(steps + 1)]
    return team_trial.TeamTrial(end, fitness=0.0, steps=steps, rows=rows,
                                gaits={'a': [16] * steps, 'b': [20] * steps},
                                contact={'a': list(contact), 'b': [False] * steps})


def test_which_cycles_count_as_observations_of_a_gait():
    arena = arena_config.ArenaConfig()
    obs = gait_estimate.cycle_observations(_trial(6), 'a', arena)
    assert len(obs) == 5 and all(o[0] == 16 and o[1] == pytest.approx(10.0) for o in obs)
    assert len(gait_estimate.cycle_observations(_trial(6, team_trial.END_LEFT_ARENA), 'a',
                                                arena)) == 4     # the cut-short last cycle
    assert len(gait_estimate.cycle_observations(_trial(6, contact_at=(2, 3)), 'a',
                                                arena)) == 3     # the box moved it
    assert len(gait_estimate.cycle_observations(_trial(6, near_at=(3,)), 'a',
                                                arena)) == 3     # rows 3: cycles 2 and 3
    no_gaits = _trial(6)
    no_gaits = dataclasses.replace(no_gaits, gaits={'a': [], 'b': []})
    assert gait_estimate.cycle_observations(no_gaits, 'a', arena) == []
    # the records keep the first cycle, from rest (previous 0)
    records = gait_estimate.cycle_records(_trial(6), 'a', arena)
    assert [r[:2] for r in records] == [(0, 16)] + [(16, 16)] * 5
    assert records[0][2:] == pytest.approx((10.0, 0.0, 0.0))


# --- the log and the RunTeam result

def test_the_log_is_durable_and_a_torn_last_line_is_dropped(tmp_path):
    log = anytime.TestLog(tmp_path / 'log.jsonl')
    for g in (2, 4):
        log.append({'key': [2, g, 0], 'trial': {'fitness': g}})
    with open(log.path, 'a') as f:
        f.write('{"key": [2, 6, 0], "tri')                 # a crash during the write
    again = anytime.TestLog(log.path).load()
    assert sorted(again.entries) == [(2, 2, 0), (2, 4, 0)]
    assert log.path.read_text().count('\n') == 2         # cut back to the last whole line
    assert [e['trial']['fitness'] for e in again.upto((2, 3, 99))] == [2]
    log.path.write_text('not json\n' + log.path.read_text())
    with pytest.raises(ValueError, match='line 1'):
        anytime.TestLog(log.path).load()


def _pose(x, y, heading):
    from servobot_sim.units import to_metres
    position = types.SimpleNamespace(x=to_metres(x), y=to_metres(y), z=0.0)
    orientation = types.SimpleNamespace(x=0.0, y=0.0, z=math.sin(heading / 2),
                                        w=math.cos(heading / 2))
    return types.SimpleNamespace(pose=types.SimpleNamespace(position=position,
                                                            orientation=orientation))


def test_a_runteam_result_becomes_a_trial_and_missing_gaits_are_replayed():
    from servobot_lab import lab as lab_module
    rng = np.random.default_rng(5)
    ga, gb = _genes(rng, 2)
    lab_trial = lab_module.run_team(lab_module.Lab(seeds={'a': 3, 'b': 4}), ga, gb)
    result = types.SimpleNamespace(
        steps=lab_trial.steps, fitness=lab_trial.fitness, end_reason=lab_trial.end_reason,
        message='', predicted_fitness=math.nan, worst_offset_pulses=0,
        robot_a_path=[_pose(*p) for p in lab_trial.paths['a']],
        robot_b_path=[_pose(*p) for p in lab_trial.paths['b']],
        box_path=[_pose(x, y, 0.0) for x, y in lab_trial.paths['box']],
        robot_a_gaits=[], robot_b_gaits=[],            # a server that reports no gaits
        robot_a_contact=list(lab_trial.contact['a']), robot_b_contact=list(lab_trial.contact['b']))
    trial = team_trial.trial_from_result(result, ga, gb)
    assert trial.gaits == lab_trial.gaits
    assert np.allclose(trial.paths['a'], lab_trial.paths['a'], atol=1e-9)
    assert trial.fitness == lab_trial.fitness
    # a server reporting a gait outside 0..31 is refused, naming the field, before it is used
    result.robot_a_gaits = list(lab_trial.gaits['a'])
    result.robot_a_gaits[0] = 200
    with pytest.raises(ValueError, match=r'result.robot_a_gaits\[0\] = 200 is out of range 0..31'):
        team_trial.trial_from_result(result, ga, gb)
    result.robot_a_gaits, result.fitness = list(lab_trial.gaits['a']), math.nan
    with pytest.raises(ValueError, match='result.fitness = nan: a trial that ended .* must carry'):
        team_trial.trial_from_result(result, ga, gb)


# --- whole runs with the in-process lab robots

def started(cfg, folder, robots=None):
    run = Evolution(cfg, make_evaluator(cfg), folder, robots=robots or Counting())
    run.start()
    return run


def uninterrupted(cfg, folder):
    run = started(cfg, folder)
    assert run.run()
    return folder


def same_files(part, whole, names):
    for name in names:
        assert (part / name).read_bytes() == (whole / name).read_bytes(), name

def test_a_model_update_run_logs_every_test_and_keeps_every_model(tmp_path):
    cfg = small()
    robots = Counting()
    run = Evolution(cfg, make_evaluator(cfg), tmp_path, robots=robots)
    run.start()
    assert run.run()
    # stage 1 at 0, 2, 4; stage 2 at 4, 8, 12: six tests of two teams
    log = anytime.TestLog(tmp_path / anytime.LOG).load()
    assert sorted({k[:2] for k in log.entries}) == [(1, 0), (1, 2), (1, 4), (2, 4), (2, 8),
                                                     (2, 12)]
    assert len(log.entries) == robots.calls == 12
    rows = list(__import__('csv').DictReader(open(tmp_path / anytime.ROWS_CSV)))
    assert len(rows) == 12 and rows[-1]['robot_trial'] == '12'
    models = list(__import__('csv').DictReader(open(tmp_path / anytime.MODELS_CSV)))
    assert [m['version'] for m in models] == [str(v) for v in range(7)]
    for m in models:
        for robot in ('a', 'b'):
            table = gait_tables.load_gait_table(tmp_path / m[f'file_{robot}'])
            assert table.sha256 == m[f'sha256_{robot}']
    gap = [float(r['reality_gap']) for r in rows]
    assert all(math.isnan(g) or g >= -1.0 for g in gap)
    assert (tmp_path / 'result.yaml').read_text().count('robot_trials: 12') == 1


def test_the_model_update_learns_the_robots_gaits():
    from servobot_lab import calibrate
    from servobot_lab import lab as lab_module
    cfg = small(**{'stage2.generations': 8, 'evaluator.gait_table': 'ideal',
                   'anytime.extra_teams': 3})
    run = Evolution(cfg, make_evaluator(cfg), robots=lab_robots.LabRobots((3, 4)))
    run.run()
    truth = gait_tables.GaitTable.from_dict(calibrate.calibrate_lab(
        'a', lab=lab_module.Lab(seeds={'a': 3, 'b': 4})).table())
    table, prior = run.anytime.tables[0], gait_tables.load_gait_table('ideal')
    seen = [g for g in range(1, 32) if table.cycles[g]]
    assert len(seen) >= 3
    err = np.abs(table.distance[seen] - truth.distance[seen]).mean()
    err_prior = np.abs(prior.distance[seen] - truth.distance[seen]).mean()
    assert err < 0.3 * err_prior


def test_fitness_biasing_tests_stage_2_only_and_biases_the_run(tmp_path):
    cfg = small(**{'anytime.update': 'bias'})

    class Measured(Counting):
        """Robots that measure every team at 5000."""

        def run_team(self, genes_a, genes_b, max_steps, key):
            trial = super().run_team(genes_a, genes_b, max_steps, key)
            return dataclasses.replace(trial, fitness=5000.0)
    robots = Measured()
    run = Evolution(cfg, make_evaluator(cfg), tmp_path, robots=robots)
    run.start()
    run.run()
    log = anytime.TestLog(tmp_path / anytime.LOG).load()
    assert sorted({k[:2] for k in log.entries}) == [(2, 4), (2, 8), (2, 12)]
    assert len(run.anytime.bias) == 6 and run.anytime.version == 0
    betas, moved = [], 0
    raw, biased = run.anytime.base_evaluator, run.evaluator
    for entry in log.entries.values():
        ga, gb = np.array(entry['genes_a'], np.uint8), np.array(entry['genes_b'], np.uint8)
        betas.append(anytime.bias_factor(entry['trial']['fitness'], entry['predicted_run'],
                                         run.anytime.epsilon, 10.0))
        share = run.anytime.bias.member('a', ga)[0] * run.anytime.bias.member('b', gb)[0]
        zero = np.zeros(1, np.int64)
        assert biased.evaluate_team(ga[None], gb[None], zero, zero)[0] == pytest.approx(
            raw.evaluate_team(ga[None], gb[None], zero, zero)[0] * share)
        moved += abs(share - 1.0) > 0.01
    assert any(abs(b - 1.0) > 0.01 for b in betas) and moved > 0


# --- the honest prediction

def _learning(cfg):
    resolved = resolve_model(cfg)
    learning = anytime.AnytimeLearning(cfg, resolved)
    learning.evaluator(make_evaluator(cfg, resolved))
    return learning


def _ideal_with_spread(folder):
    """A table file: the ideal rows with servobot's measured spread."""
    table = anytime.with_spread(gait_tables.load_gait_table('ideal'),
                                gait_tables.load_gait_table('servobot'))
    path = folder / 'ideal_spread.yaml'
    path.write_text(json.dumps(table.to_dict()))
    return str(path)


def test_the_honest_prediction_is_the_noisy_mean_on_its_own_stream(tmp_path):
    """A tested team's prediction is its mean fitness over anytime.predict_trials trials of the
    model at execution noise 1, keyed (seed, 6, generation, stage x 2^24 + trial): far below
    the deterministic fitness of a team that the noise breaks, and the same whatever the
    run's own noise. The ideal table has no spread: the prediction takes servobot's."""
    from servobot_sim.batch import BatchEvaluator
    n = 200
    cfg = small(**{'evaluator.gait_table': 'ideal', 'evaluator.arena': 'classic',
                   'anytime.predict_trials': n})
    learning = _learning(cfg)
    team = (TEAM.genes_a, TEAM.genes_b)
    honest, spent = learning.predict(2, 4, [team, team])
    assert spent == 2 * n
    one = np.zeros(1, np.int64)
    deterministic = learning.base_evaluator.evaluate_team(TEAM.genes_a[None],
                                                          TEAM.genes_b[None], one, one)[0]
    assert deterministic == 15625.0 and 0.0 < honest[0] < 0.5 * deterministic
    # by hand: the ideal rows with servobot's spread, at execution noise 1, on stream 6
    spread = gait_tables.load_gait_table('servobot')
    tables = [anytime.with_spread(t, spread) for t in learning.start_tables]
    assert np.array_equal(tables[0].distance, learning.start_tables[0].distance)
    assert np.array_equal(tables[0].turn_sd, spread.turn_sd)
    noisy = BatchEvaluator(dataclasses.replace(learning.arena, execution_noise=1.0), tables)
    index = np.zeros(n, np.int64)
    for i in (0, 1):
        ids = 2 * anytime.STAGE_TRIAL_IDS + np.arange(i * n, (i + 1) * n, dtype=np.int64)
        by_hand = noisy.evaluate_team(TEAM.genes_a[None], TEAM.genes_b[None], index, index,
                                      noise_key=(cfg['seed'], evaluator_mod.STREAM_HONEST, 4),
                                      trial_ids=ids)
        assert honest[i] == float(np.mean(by_hand))
    assert honest[0] != honest[1]                                 # another team's trials
    assert learning.predict(2, 4, [team])[0] == honest[:1]        # reproducible
    assert learning.predict(1, 4, [team])[0] != honest[:1]        # stage 1's own trials
    assert learning.predict(2, 5, [team])[0] != honest[:1]        # and each generation's
    streams = [v for k, v in vars(evaluator_mod).items() if k.startswith('STREAM_')]
    assert len(set(streams)) == len(streams) == 7 and evaluator_mod.STREAM_HONEST == 6
    # the same table with its spread: deterministic, and at noise 0.5 on the run's streams
    arena = tmp_path / 'arena.yaml'
    arena.write_text('preset: classic\nexecution_noise: 0.5\n')
    table = _ideal_with_spread(tmp_path)
    runs = [_learning(dict(cfg, **{'evaluator.gait_table': table, 'evaluator.arena': a}))
            for a in ('classic', str(arena))]
    assert [r.predict(2, 4, [team])[0] for r in runs] == [honest[:1], honest[:1]]
    on_run = [r.score(r.base_evaluator, [team], evaluator_mod.STREAM_PREDICT, 4)[0][0]
              for r in runs]
    assert on_run[0] == deterministic and on_run[1] != on_run[0]


def _rows(path):
    """anytime.csv, typed."""
    with open(path, newline='') as f:
        rows = list(csv.DictReader(f))
    text = {'end_reason'}
    ints = {'test', 'stage', 'generation', 'team', 'robot_trial', 'model_version'}
    return [{k: v if k in text else int(v) if k in ints else float(v) for k, v in r.items()}
            for r in rows]


def test_a_table_without_a_spread_is_predicted_with_the_spread_tables():
    """Each speed level's spread from the spread table's level, or its speed-0 rows; a table
    with a spread keeps its own."""
    from servobot_testing.tables import with_speeds
    bare = with_speeds(gait_tables.load_gait_table('ideal'), seed=3)
    assert not bare.has_spread
    speed = gait_tables.load_gait_table('servobot_speed')
    paper = gait_tables.load_gait_table('servobot')
    for spread, level_of in ((speed, lambda s: speed.at_speed(s)), (paper, lambda s: paper)):
        table = anytime.with_spread(bare, spread)
        for s in range(genes.SPEED_LEVELS):
            got, want = table.at_speed(s), level_of(s)
            assert np.array_equal(got.distance, bare.at_speed(s).distance)
            assert np.array_equal(got.distance_sd, want.distance_sd)
            assert np.array_equal(got.turn_sd, want.turn_sd)
    assert anytime.with_spread(speed, paper) is speed


def test_a_checkpoint_from_before_the_honest_prediction_restores(tmp_path):
    """Its rows lack predicted_run: their prediction was the run's own evaluation."""
    cfg = small()
    learning = anytime.AnytimeLearning(cfg, resolve_model(cfg), tmp_path)
    state = learning.state()
    row = {f: 0 for f in anytime.ROW_FIELDS if f != 'predicted_run'}
    row.update(predicted_fitness=1234.5, end_reason='max_steps')
    state['rows'] = [row]
    learning.restore(state)
    assert _rows(tmp_path / anytime.ROWS_CSV)[0]['predicted_run'] == 1234.5


# the ideal model until the first robot test, which comes in stage 2 and runs TEAM
HONEST = {'evaluator.gait_table': 'ideal', 'evaluator.arena': 'classic',
          'anytime.stage1_every': 0}


@pytest.fixture
def tested_team(monkeypatch):
    """Stage 2's robot tests run TEAM first: the small runs' own teams score 0 everywhere."""
    original = anytime.AnytimeLearning.candidates

    def candidates(self, stage, *args):
        teams = original(self, stage, *args)
        if stage == 2:
            teams = [(TEAM.genes_a.copy(), TEAM.genes_b.copy())] + teams[:-1]
        return teams
    monkeypatch.setattr(anytime.AnytimeLearning, 'candidates', candidates)


class ServerPredicts(Counting):
    """Robots whose RunTeam server reports a prediction of its own (from its own tables)."""

    def run_team(self, genes_a, genes_b, max_steps, key):
        trial = super().run_team(genes_a, genes_b, max_steps, key)
        return dataclasses.replace(trial, predicted_fitness=123456.0)


@pytest.mark.parametrize('update', ['model', 'bias'])
def test_robot_tests_are_judged_on_the_honest_prediction(tmp_path, tested_team, update):
    """anytime.csv and the log: the prediction is the honest one, the reality gap against it,
    the run's own (deterministic) evaluation beside it; fitness biasing's factor scales that
    one. The server's own prediction is logged, and changes nothing."""
    # a wide limit, so that neither factor of a team measured 0 is clipped
    cfg = small(**HONEST, **{'anytime.update': update, 'anytime.bias_limit': 1000.0})
    run = started(cfg, tmp_path / 'a')
    assert run.run()
    rows = _rows(tmp_path / 'a' / anytime.ROWS_CSV)
    log = anytime.TestLog(tmp_path / 'a' / anytime.LOG).load()
    assert len(rows) == 6
    assert 0.0 < rows[0]['predicted_fitness'] < 0.5 * rows[0]['predicted_run'] == 7812.5
    for row in rows:
        assert row['reality_gap'] == pytest.approx(team_trial.reality_gap(
            row['measured_fitness'], row['predicted_fitness']), nan_ok=True)
        entry = log.get((2, row['generation'], row['team']))
        assert entry['predicted_fitness'] == row['predicted_fitness']
        assert entry['predicted_run'] == row['predicted_run']
    if update == 'bias':
        first = [r for r in rows if r['stage'] == 2][:2]
        expected = [math.log(anytime.bias_factor(r['measured_fitness'], r['predicted_run'],
                                                 run.anytime.epsilon, cfg['anytime.bias_limit']))
                    for r in first]
        assert run.anytime.bias.log_beta[:2] == pytest.approx(expected)
    again = Evolution(cfg, make_evaluator(cfg), tmp_path / 'b', robots=ServerPredicts())
    again.start()
    assert again.run()
    entry = anytime.TestLog(tmp_path / 'b' / anytime.LOG).load().get((2, 4, 0))
    assert entry['trial']['server_predicted'] == 123456.0
    same_files(tmp_path / 'b', tmp_path / 'a', ('generations.csv', anytime.ROWS_CSV,
                                                anytime.MODELS_CSV, 'best_team.yaml'))
    if update == 'model':
        # predict_trials 0: the run's own evaluation, as runs from before the key
        legacy = started(dict(cfg, **{'anytime.predict_trials': 0}), tmp_path / 'c')
        assert legacy.run()
        rows = _rows(tmp_path / 'c' / anytime.ROWS_CSV)
        assert rows[0]['predicted_fitness'] == 15625.0
        assert all(r['predicted_fitness'] == r['predicted_run'] for r in rows)


RESUMED = {'default': {}, 'honest': HONEST,
           'speed': {'layout': 'speed', 'evaluator.gait_table': 'servobot_speed'}}


@pytest.mark.parametrize('case', list(RESUMED))
def test_a_stop_and_resume_is_byte_identical_and_never_repeats_a_robot_trial(tmp_path, case,
                                                                             request):
    """Also with a tested team that scores (its honest prediction), and for a model update of
    speed tables."""
    if case == 'honest':
        request.getfixturevalue('tested_team')
    cfg = small(**RESUMED[case])
    whole = uninterrupted(cfg, tmp_path / 'whole')
    part = tmp_path / 'part'
    robots = Counting()
    run = started(cfg, part, robots)

    class StopAfter:
        def is_set(self):
            return run.stage == 2 and run.generation >= 6
    run.run(StopAfter())
    first = robots.calls
    again = Counting()
    resumed = Evolution.resume(part, robots=again)
    assert resumed.run()
    assert first + again.calls == (6 if case == 'honest' else 12)
    same_files(part, whole, ('generations.csv', anytime.ROWS_CSV, anytime.MODELS_CSV,
                             anytime.LOG, 'best_team.yaml', 'elite_team.yaml'))
    rows = _rows(part / anytime.ROWS_CSV)
    if case == 'honest':
        assert 0.0 < rows[0]['predicted_fitness'] < rows[0]['predicted_run']
    if case == 'speed':
        with open(part / anytime.MODELS_CSV, newline='') as f:
            models = list(csv.DictReader(f))
        last = gait_tables.load_gait_table(part / models[-1]['file_a'])
        assert last.has_speed and last.sha256 != run.anytime.start_tables[0].sha256


def test_a_resume_from_an_old_checkpoint_replays_logged_trials_instead_of_rerunning(tmp_path):
    """As after kill -9: trials logged after the last checkpoint are read back, not run."""
    cfg = small()
    whole = uninterrupted(cfg, tmp_path / 'whole')
    part = tmp_path / 'part'
    run = started(cfg, part)
    saved = {}
    original = run.checkpoint

    def checkpoint():
        original()
        if run.stage == 2 and run.generation == 4 and 'copy' not in saved:
            saved['copy'] = (part / 'checkpoint.npz').read_bytes()
    run.checkpoint = checkpoint
    run.run()
    (part / 'checkpoint.npz').write_bytes(saved['copy'])   # back to before stage 2's tests
    again = Counting()
    resumed = Evolution.resume(part, robots=again)
    assert resumed.run()
    assert again.calls == 0                                 # every trial came from the log
    same_files(part, whole, ('generations.csv', anytime.ROWS_CSV, anytime.LOG,
                             'best_team.yaml'))


def test_robots_that_vanish_pause_the_run_and_it_resumes_without_losing_work(tmp_path):
    cfg = small()
    whole = uninterrupted(cfg, tmp_path / 'whole')
    part = tmp_path / 'part'
    run = started(cfg, part, Counting(fail_from=7))   # the 4th test's second team fails
    with pytest.raises(RobotsUnavailableError, match='link_lost'):
        run.run()
    log = anytime.TestLog(part / anytime.LOG).load()
    assert len(log.entries) == 7                 # the one that ran is kept
    rows = read_csv(part / 'generations.csv')
    assert (rows[-1]['stage'], rows[-1]['generation']) == (2, 3)
    again = Counting()
    resumed = Evolution.resume(part, robots=again)
    assert resumed.run() and again.calls == 5
    same_files(part, whole, ('generations.csv', anytime.ROWS_CSV, anytime.LOG))


def test_an_edited_log_is_refused_on_resume(tmp_path):
    cfg = small()
    run = Evolution(cfg, make_evaluator(cfg), tmp_path, robots=Counting(fail_from=3))
    run.start()
    with pytest.raises(RobotsUnavailableError):
        run.run()
    lines = (tmp_path / anytime.LOG).read_text().splitlines()
    entry = json.loads(lines[2])
    entry['genes_a'][1][0][0] = (entry['genes_a'][1][0][0] + 1) % 32
    lines[2] = json.dumps(entry)
    (tmp_path / anytime.LOG).write_text('\n'.join(lines) + '\n')
    resumed = Evolution.resume(tmp_path, robots=Counting())
    with pytest.raises(RunError, match='another team'):
        resumed.run()


def test_the_model_update_runs_with_the_speed_layout(tmp_path):
    """layout speed with anytime.update model is accepted: a tiny run with in-process lab
    robots re-estimates both speed tables, every level, at every test."""
    cfg = small(layout='speed', **{'evaluator.gait_table': 'servobot_speed',
                                   'anytime.update': 'model'})
    run = started(cfg, tmp_path)
    assert run.run()
    assert run.anytime.version == 6
    for table, start in zip(run.anytime.tables, run.anytime.start_tables):
        assert table.has_speed and table.calibration['version'] == 6
        assert table.calibration['prior_sha256'] == start.sha256 != table.sha256
        assert any(table.at_speed(s).cycles[g] for s in range(1, genes.SPEED_LEVELS)
                   for g in range(1, 32))
    log = anytime.TestLog(tmp_path / anytime.LOG).load()
    ran = {g for e in log.entries.values() for g in e['trial']['gaits']['a']}
    assert max(ran) >= 32                                         # codes at speed levels


def test_bad_anytime_settings_name_the_key():
    with pytest.raises(ValueError, match=r'anytime\.every = 0 is out of range'):
        config.validate(dict(config.default_config(), **{'anytime.every': 0}))
    with pytest.raises(ValueError, match=r"anytime\.update = 'x'"):
        config.validate(dict(config.default_config(), **{'anytime.update': 'x'}))
    with pytest.raises(ValueError, match=r'anytime\.predict_trials = 10001 is out of range '
                                         r'0\.\.10000'):
        config.validate(dict(config.default_config(), **{'anytime.predict_trials': 10001}))
    assert config.flatten({'anytime': {'robots': False}})['anytime.robots'] is False
    assert config.validate(dict(config.default_config(),
                                **{'anytime.robots': False}))['anytime.robots'] == 'off'
    cfg = small(**{'anytime.spread_table': 'ideal'})
    with pytest.raises(ValueError, match='anytime.spread_table'):
        Evolution(cfg, make_evaluator(cfg))


def test_a_copied_folder_keeps_its_log(tmp_path):
    cfg = small(**{'stage2.generations': 4})
    run = Evolution(cfg, make_evaluator(cfg), tmp_path / 'a', robots=Counting(fail_from=2))
    run.start()
    with pytest.raises(RobotsUnavailableError):
        run.run()
    shutil.copytree(tmp_path / 'a', tmp_path / 'b')
    again = Counting()
    assert Evolution.resume(tmp_path / 'b', robots=again).run()
    log = anytime.TestLog(tmp_path / 'b' / anytime.LOG).load()
    assert again.calls + 2 == len(log.entries) == 8


def test_lab_robots_are_chosen_by_seed_and_their_trials_repeat_by_key():
    from servobot_lab import lab as lab_module
    lab = lab_module.Lab(seeds={'a': 7})
    assert lab.robots['a'].legs.params.deviations.seed == 7
    assert lab.robots['b'].legs.params.deviations.seed == 2       # the YAML's
    for bad, field in (({'c': 3}, 'seeds'), ({'a': -1}, 'seeds.a')):
        with pytest.raises(ValueError, match=field):
            lab_module.Lab(seeds=bad)
    rng = np.random.default_rng(11)
    ga, gb = _genes(rng, 2)
    robots = lab_robots.LabRobots((3, 4))
    paths = [robots.run_team(ga, gb, 30, key).paths['a'] for key in ((2, 0, 0), (2, 0, 0),
                                                                      (2, 0, 1))]
    assert np.array_equal(paths[0], paths[1])
    assert not np.array_equal(paths[0], paths[2])                  # other foot-slip draws
    other = lab_robots.LabRobots((5, 6)).run_team(ga, gb, 30, (2, 0, 0)).paths['a']
    assert not np.array_equal(paths[0], other)
