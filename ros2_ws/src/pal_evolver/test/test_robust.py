"""Robust evaluation (evaluator.noise_trials, evaluator.robust): the quantile's rule, the keys of
the K noisy trials against the scalar reference model, K = 1 reproducing a run without it, and
robust runs (plain and anytime) that resume byte-identically."""
import hashlib
import json
import pathlib
import threading

import numpy as np
import pytest
import yaml

from pal_evolver import config
from pal_evolver.evaluator import (
    STREAM_STAGE1,
    STREAM_STAGE2,
    make_evaluator,
    model_from_resolved,
    robust_fitness,
)
from pal_evolver.evolution import Evolution
from servobot_lab import lab_robots
from servobot_sim import arena_config, gait_tables, model, team_io

# a team that pushes the box on the ideal table and classic arena (servobot_sim's test data)
TEAM = team_io.load_team_yaml(pathlib.Path(__file__).resolve().parents[2] / 'servobot_sim' /
                              'test' / 'data' / 'team_ideal_seed3.yaml')


def small(tmp_path, **over):
    """A small run on the classic arena with execution noise, on the ideal table with a
    spread: the test team's model, made noisy."""
    arena = tmp_path / 'noisy_arena.yaml'
    arena.write_text('preset: classic\nexecution_noise: 1.0\n')
    ideal = gait_tables.load_gait_table('ideal')
    table = tmp_path / 'spread.yaml'
    table.write_text(yaml.safe_dump({'description': 'ideal, with a spread', 'gaits': [
        {'gait': g, 'distance': float(ideal.distance[g]), 'turn': float(ideal.turn[g]),
         'distance_sd': 0.3, 'turn_sd': 2.0} for g in range(1, 32)]}))
    cfg = config.default_config()
    cfg.update({'population_size': 8, 'stage1.generations': 4, 'stage2.generations': 12,
                'pal.period': 4, 'output.checkpoint_every': 3, 'evaluator.arena': str(arena),
                'evaluator.gait_table': str(table), 'evaluator.rescore_trials': 5})
    cfg.update(over)
    return config.absolute_paths(config.validate(cfg))


# --- the rule

def test_the_quantile_is_the_smallest_score_that_p_percent_of_the_trials_do_not_exceed():
    scores = np.array([[4.0, 1.0, 3.0, 2.0], [10.0, 10.0, 0.0, 10.0]])
    assert robust_fitness(scores, 'mean').tolist() == [2.5, 7.5]
    expect = {'q0': [1, 0], 'q25': [1, 0], 'q26': [2, 10], 'q50': [2, 10], 'q51': [3, 10],
              'q75': [3, 10], 'q76': [4, 10], 'q100': [4, 10]}
    for robust, values in expect.items():
        assert robust_fitness(scores, robust).tolist() == values, robust
    one = np.array([[7.0], [3.0]])     # one trial: every rule gives it
    for robust in ('mean', 'q0', 'q25', 'q100'):
        assert robust_fitness(one, robust).tolist() == [7.0, 3.0]
    # a quantile at a rank boundary is exact in integers: q10 of 10 trials is the worst one
    assert robust_fitness(np.arange(10.0)[None, ::-1], 'q10').tolist() == [0.0]
    assert robust_fitness(np.arange(10.0)[None, ::-1], 'q11').tolist() == [1.0]


@pytest.mark.parametrize('value', ['median', 'q', 'q101', 'q-5', 'q2.5', 'Q25', ' q25', 25])
def test_a_bad_robust_rule_is_refused_naming_the_field(value):
    cfg = dict(config.default_config(), **{'evaluator.robust': value})
    with pytest.raises(ValueError, match=r'evaluator\.robust'):
        config.validate(cfg)


@pytest.mark.parametrize('value', [0, -1, 257, 2.5, 'four', True])
def test_a_bad_noise_trials_is_refused_naming_the_field_and_range(value):
    cfg = dict(config.default_config(), **{'evaluator.noise_trials': value})
    with pytest.raises(ValueError, match=r'evaluator\.noise_trials'):
        config.validate(cfg)


def test_noise_trials_without_execution_noise_is_refused_with_the_reason(tmp_path):
    cfg = dict(small(tmp_path), **{'evaluator.noise_trials': 4, 'evaluator.arena': 'classic'})
    with pytest.raises(ValueError, match=r'evaluator\.noise_trials = 4 needs execution noise'):
        make_evaluator(cfg)


# --- the keys

def _chromosomes(seed, n):
    rng = np.random.default_rng(seed)
    genes = np.zeros((n, 2, 9, 2), np.uint8)
    genes[..., 0] = rng.integers(0, 32, (n, 2, 9))
    genes[..., 1] = rng.integers(1, 6, (n, 2, 9))
    return genes


@pytest.mark.parametrize('robust', ['mean', 'q25', 'q0'])
def test_k_trials_are_keyed_t_times_k_plus_k_and_match_the_scalar_model(tmp_path, robust):
    cfg = small(tmp_path, **{'evaluator.noise_trials': 3, 'evaluator.robust': robust})
    evaluator = make_evaluator(cfg)
    arena, tables = model_from_resolved(evaluator.resolved)
    genes_a = np.concatenate([TEAM.genes_a[None], _chromosomes(1, 3)])
    genes_b = np.concatenate([TEAM.genes_b[None], _chromosomes(2, 3)])
    pairs = np.array([0, 1, 0, 3, 0, 2]), np.array([0, 2, 0, 0, 1, 0])
    evaluator.set_noise_key((cfg['seed'], STREAM_STAGE2, 7))
    got = evaluator.evaluate_team(genes_a, genes_b, *pairs)
    trials = np.array([[model.run_trial(genes_a[ia], genes_b[ib], config=arena, table=tables,
                                        noise_key=(cfg['seed'], STREAM_STAGE2, 7, t * 3 + k))
                        .fitness for k in range(3)] for t, (ia, ib) in enumerate(zip(*pairs))])
    assert np.ptp(trials, axis=1).max() > 0     # the noise moves the team's trials
    np.testing.assert_allclose(got, robust_fitness(trials, robust), rtol=0, atol=1e-9)
    # the same request again gives the same numbers; one trial each is the k = 0 trials' kin
    assert np.array_equal(evaluator.evaluate_team(genes_a, genes_b, *pairs), got)
    each = evaluator.evaluate_team(genes_a, genes_b, *pairs, each_trial=True)
    np.testing.assert_allclose(each, [model.run_trial(
        genes_a[ia], genes_b[ib], config=arena, table=tables,
        noise_key=(cfg['seed'], STREAM_STAGE2, 7, t)).fitness
        for t, (ia, ib) in enumerate(zip(*pairs))], rtol=0, atol=1e-9)


def test_stage_one_takes_the_k_trials_too(tmp_path):
    cfg = small(tmp_path, **{'evaluator.noise_trials': 4, 'evaluator.robust': 'q50'})
    evaluator = make_evaluator(cfg)
    arena, tables = model_from_resolved(evaluator.resolved)
    genes = np.concatenate([TEAM.genes_b[None], _chromosomes(3, 2)])
    evaluator.set_noise_key((cfg['seed'], STREAM_STAGE1, 2))
    got = evaluator.evaluate_solo(genes, robot='b')
    trials = np.array([[model.run_trial(None, genes[t], config=arena, table=tables,
                                        stage=arena_config.STAGE_APPROACH,
                                        noise_key=(cfg['seed'], STREAM_STAGE1, 2, t * 4 + k))
                        .fitness for k in range(4)] for t in range(3)])
    assert np.ptp(trials, axis=1).max() > 0
    np.testing.assert_allclose(got, robust_fitness(trials, 'q50'), rtol=0, atol=1e-9)


BIG = {'population_size': 16, 'stage1.generations': 30, 'stage2.generations': 40}
# generations of the run below, as main computed them before robust evaluation existed
BEFORE_ROBUST = 'fc10378e291075ef9e3f07e7c0b36f6dd38890304cf03b5ff315ad846f9f5d22'


@pytest.mark.parametrize('robust', [None, 'mean', 'q0'])
def test_one_noise_trial_is_the_run_before_robust_evaluation(tmp_path, robust):
    over = dict(BIG)
    if robust is not None:
        over.update({'evaluator.noise_trials': 1, 'evaluator.robust': robust})
    cfg = small(tmp_path, **over)
    run = Evolution(cfg, make_evaluator(cfg))
    run.run()
    rows = [[r[k] for k in ('stage', 'generation', 'elite_team_fitness', 'mean_fitness_a',
                            'mean_fitness_b', 'trials')] for r in run.records]
    assert run.best_team['fitness'] > 0
    assert hashlib.sha256(json.dumps(rows).encode()).hexdigest() == BEFORE_ROBUST


def test_a_robust_run_counts_k_trials_per_evaluation_and_differs_from_one_trial(tmp_path):
    one = Evolution(small(tmp_path, **BIG), make_evaluator(small(tmp_path, **BIG)))
    one.run()
    cfg = small(tmp_path, **BIG, **{'evaluator.noise_trials': 3, 'evaluator.robust': 'mean'})
    run = Evolution(cfg, make_evaluator(cfg))
    run.run()
    k, period = cfg['population_size'], cfg['pal.period']
    spent = np.diff([0] + [r['trials'] for r in run.records])
    for record, n in zip(run.records, spent):
        if record['stage'] == 1:
            assert n == 3 * 2 * k
        else:      # the scheme's evaluations, 3 trials each, and the elite's 5 re-scoring
            assert n == 3 * (k * k if record['generation'] % period == 0 else 2 * k) + 5
    assert run.trials == run.evaluator.trials
    assert run.best_team['fitness'] > 0
    assert [r['mean_fitness_a'] for r in run.records] != \
        [r['mean_fitness_a'] for r in one.records]


# --- resume

def _stopped_and_whole(cfg, tmp_path, robots=None, at=7):
    whole = Evolution(cfg, make_evaluator(cfg), tmp_path / 'whole',
                      robots=robots() if robots else None)
    whole.start()
    assert whole.run()
    stop = threading.Event()

    def stop_at(run, record, changed):
        if record['stage'] == 2 and record['generation'] == at:
            stop.set()
    part = Evolution(cfg, make_evaluator(cfg), tmp_path / 'part', stop_at,
                     robots=robots() if robots else None)
    part.start()
    assert not part.run(stop)
    resumed = Evolution.resume(tmp_path / 'part', robots=robots() if robots else None)
    assert resumed.run()
    return tmp_path / 'part', tmp_path / 'whole'


def test_a_robust_run_resumes_byte_identically(tmp_path):
    cfg = small(tmp_path, **BIG, **{'evaluator.noise_trials': 3, 'evaluator.robust': 'q25',
                                     'output.checkpoint_every': 7})
    part, whole = _stopped_and_whole(cfg, tmp_path, at=23)
    for name in ('generations.csv', 'best_team.yaml', 'elite_team.yaml', 'config.yaml'):
        assert (part / name).read_bytes() == (whole / name).read_bytes(), name


def test_a_robust_anytime_run_resumes_byte_identically(tmp_path):
    cfg = small(tmp_path, **{'evaluator.noise_trials': 3, 'evaluator.robust': 'q25',
                             'anytime.robots': 'lab', 'anytime.every': 1,
                             'anytime.stage1_every': 2, 'output.checkpoint_every': 100})
    part, whole = _stopped_and_whole(cfg, tmp_path, lambda: lab_robots.LabRobots((3, 4)), 6)
    for name in ('generations.csv', 'anytime.csv', 'models.csv', 'robot_tests.jsonl',
                 'best_team.yaml', 'elite_team.yaml'):
        assert (part / name).read_bytes() == (whole / name).read_bytes(), name
    rows = (whole / 'anytime.csv').read_text().splitlines()
    assert len(rows) > 4   # robot tests in both stages happened and were logged
