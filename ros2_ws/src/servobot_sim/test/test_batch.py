"""The compiled batch evaluator equals the scalar reference, bit for bit, for every model
option and the presets, and is deterministic; the classic arena reproduces the results from
before the options. The fixtures' arena and table are the classic arena and the ideal table.
"""
import dataclasses
import hashlib
import inspect
import math
import pathlib

import numba
import numpy as np
import pytest

from servobot_sim import arena_config, batch, bench, gait_tables, genes, kernel_helpers, model
from servobot_sim.batch import BatchEvaluator
from servobot_testing.genes import chromosome
from servobot_testing.kernel import NOISE_KEY, assert_equal_to_reference, sparse
from servobot_testing.tables import full_table

DATA = pathlib.Path(__file__).resolve().parent / 'data'
CLASSIC = arena_config.ArenaConfig(**arena_config.preset_options('classic'))
# Each option at a setting where its rule acts often (and all of them at once): the bench's.
OPTION_SETTINGS = bench.BENCH_OPTIONS
# ... and the presets other than classic (the 'paper' preset is the default arena today).
PRESET_SETTINGS = {name: options for name, options in arena_config.ARENA_PRESETS.items()
                   if name != 'classic'}


def test_kernel_equals_reference_on_10000_random_teams(evaluator, rng):
    cfg, table = evaluator.config, evaluator.table
    uniform = bench.random_genes
    approach = bench.approach_genes
    results = {}
    # stage 2: uniformly random, box-approaching, and zero-repetition-heavy teams
    results['random'] = assert_equal_to_reference(
        evaluator, uniform(rng, 2500), uniform(rng, 2500), 2)
    results['approach'] = assert_equal_to_reference(
        evaluator, approach(rng, 3500, 'a', cfg, table), approach(rng, 3500, 'b', cfg, table), 2)
    results['sparse'] = assert_equal_to_reference(
        evaluator, sparse(rng, approach(rng, 1000, 'a', cfg, table)),
        sparse(rng, approach(rng, 1000, 'b', cfg, table)), 2)
    # stage 1: each robot alone
    for robot in ('a', 'b'):
        solo = np.concatenate([approach(rng, 1200, robot, cfg, table), uniform(rng, 300)])
        args = (solo, None) if robot == 'a' else (None, solo)
        results[robot] = assert_equal_to_reference(evaluator, *args, 1)
    assert sum(len(r.fitness) for r in results.values()) == 10000

    # The contact paths really ran: a good share pushed, some jointly, some scored.
    team = results['approach']
    touched = (team.field('a_pushes') > 0) | (team.field('b_pushes') > 0)
    assert touched.mean() > 0.3
    assert (team.field('joint_pushes') > 0).mean() > 0.05
    assert (team.fitness > 0).mean() > 0.05
    assert (team.field('a_cycle') == genes.PUSH).mean() > 0.2
    assert (team.steps == cfg.max_steps).any() and (team.steps < cfg.max_steps).any()
    assert (results['a'].field('a_pushes') > 0).mean() > 0.3
    assert (results['b'].fitness > cfg.box_start[0]).mean() > 0.1


def test_the_kernel_cache_is_keyed_on_every_helper_it_compiles():
    """batch._SALT hashes kernel_helpers.KERNEL_HELPERS' source: every function they call must
    be among them, or an edit to it would load a stale compiled kernel."""
    helpers = {f.__name__ for f in kernel_helpers.KERNEL_HELPERS}
    for function in kernel_helpers.KERNEL_HELPERS:
        called = {name for name in function.__code__.co_names
                  if inspect.isfunction(getattr(model, name, None))}
        assert called <= helpers, (function.__name__, called - helpers)
    assert {'resolve_step', 'push_box', 'contact_slide', 'turn_to_face', '_oblique',
            'noise_draw'} <= helpers


def test_every_model_option_has_an_equality_test():
    assert set(OPTION_SETTINGS) == set(arena_config.OPTIONS) | {'all'}


def test_every_preset_has_an_equality_test():
    assert 'paper' in PRESET_SETTINGS
    assert set(PRESET_SETTINGS) | {'classic'} == set(arena_config.ARENA_PRESETS)


@pytest.mark.parametrize('name', [*OPTION_SETTINGS, *PRESET_SETTINGS])
def test_kernel_equals_reference_for_every_option(name, spread_tables, rng):
    """Per option (and all at once, and per preset), with a different table per robot, both
    with a spread."""
    config = dataclasses.replace(CLASSIC, **{**OPTION_SETTINGS, **PRESET_SETTINGS}[name])
    assert name not in PRESET_SETTINGS or config.preset == name
    evaluator = BatchEvaluator(config, spread_tables)
    assert evaluator.noisy == (config.execution_noise > 0)
    approach, uniform = bench.approach_genes, bench.random_genes
    table_a, table_b = spread_tables
    genes_a = np.concatenate([approach(rng, 500, 'a', config, table_a),
                              sparse(rng, approach(rng, 100, 'a', config, table_a)),
                              uniform(rng, 100)])
    genes_b = np.concatenate([approach(rng, 500, 'b', config, table_b),
                              sparse(rng, approach(rng, 100, 'b', config, table_b)),
                              uniform(rng, 100)])
    team = assert_equal_to_reference(evaluator, genes_a, genes_b, 2, NOISE_KEY)
    assert_equal_to_reference(evaluator, genes_a[:150], None, 1, NOISE_KEY)
    assert_equal_to_reference(evaluator, None, genes_b[:150], 1, NOISE_KEY)
    # The rule acted: the same teams end otherwise than in the classic arena.
    classic = BatchEvaluator(CLASSIC, spread_tables).run(genes_a, genes_b)
    assert (team.state != classic.state).any(axis=1).mean() > 0.05
    assert (team.field('a_pushes') > 0).mean() > 0.15      # the contact paths ran
    assert (team.field('joint_pushes') > 0).mean() > 0.01


@pytest.mark.parametrize('preset, noise', [('classic', 0.0), ('paper', 0.0), ('paper', 1.0)])
def test_kernel_equals_reference_with_every_table_term(preset, noise, table, rng):
    """Lateral drift, first cycles from rest and after another gait, the settle into
    stand-still: per robot a table of its own, with and without noise."""
    config = arena_config.ArenaConfig(**{**arena_config.preset_options(preset),
                                         'execution_noise': noise})
    tables = (full_table(table, seed=11), full_table(table, seed=12, transitions=(4, 16, 28)))
    evaluator = BatchEvaluator(config, tables)
    assert evaluator.noisy == (noise > 0)
    approach, uniform = bench.approach_genes, bench.random_genes
    genes_a = np.concatenate([approach(rng, 400, 'a', config, tables[0]),
                              sparse(rng, approach(rng, 100, 'a', config, tables[0])),
                              uniform(rng, 200)])
    genes_b = np.concatenate([approach(rng, 400, 'b', config, tables[1]),
                              sparse(rng, approach(rng, 100, 'b', config, tables[1])),
                              uniform(rng, 200)])
    team = assert_equal_to_reference(evaluator, genes_a, genes_b, 2, NOISE_KEY)
    assert_equal_to_reference(evaluator, genes_a[:200], None, 1, NOISE_KEY)
    assert_equal_to_reference(evaluator, None, genes_b[:200], 1, NOISE_KEY)
    assert (team.field('a_pushes') > 0).mean() > 0.1      # the contact paths ran
    two = BatchEvaluator(config, tuple(t.with_terms() for t in tables)).run(genes_a, genes_b)
    assert (team.state != two.state).any(axis=1).mean() > 0.5   # and the terms acted


def test_classic_arena_reproduces_the_results_from_before_the_options(table):
    """Teams and kernel results recorded at commit 913e7ff (before the options existed), on
    the ideal table: the classic preset gives them bit for bit."""
    data = np.load(DATA / 'classic_results.npz')
    assert table == gait_tables.load_gait_table('ideal')
    evaluator = BatchEvaluator(CLASSIC, gait_tables.load_gait_table('ideal'))
    genes_a, genes_b = data['genes_a'], data['genes_b']
    runs = {'team': evaluator.run(genes_a, genes_b),
            'solo_a': evaluator.run(genes_a[:200], None, stage=1),
            'solo_b': evaluator.run(None, genes_b[:200], stage=1)}
    for name, result in runs.items():
        assert np.array_equal(result.fitness, data[f'{name}_fitness']), name
        assert np.array_equal(result.steps, data[f'{name}_steps']), name
        digest = hashlib.sha256(np.ascontiguousarray(result.state).tobytes()).hexdigest()
        assert digest == str(data[f'{name}_state_sha256']), name
    assert (runs['team'].field('joint_pushes') > 0).sum() > 50


def test_noise_is_the_same_however_a_batch_is_split_or_threaded(spread_tables, rng, table):
    config = dataclasses.replace(CLASSIC, execution_noise=1.0)
    evaluator = BatchEvaluator(config, spread_tables)
    genes_a = bench.approach_genes(rng, 2000, 'a', config, table)
    genes_b = bench.approach_genes(rng, 2000, 'b', config, table)
    threads = numba.get_num_threads()
    try:
        numba.set_num_threads(1)
        one = evaluator.run(genes_a, genes_b, noise_key=NOISE_KEY)
        numba.set_num_threads(min(2, numba.config.NUMBA_NUM_THREADS))
        two = evaluator.run(genes_a, genes_b, noise_key=NOISE_KEY)
    finally:
        numba.set_num_threads(threads)
    assert np.array_equal(one.state, two.state)
    ids = np.arange(2000)
    for size in (1, 7, 300):
        parts = [evaluator.evaluate_team(genes_a[i:i + size], genes_b[i:i + size],
                                         noise_key=NOISE_KEY, trial_ids=ids[i:i + size])
                 for i in range(0, 2000 if size > 7 else 30, size)]
        joined = np.concatenate(parts)
        assert np.array_equal(joined, one.fitness[:len(joined)]), size
    # another generation draws other noise; without noise the key changes nothing
    other = evaluator.run(genes_a, genes_b, noise_key=(11, 2, 38))
    assert not np.array_equal(other.state, one.state)
    exact = BatchEvaluator(CLASSIC, spread_tables)
    assert not exact.noisy
    assert np.array_equal(exact.run(genes_a, genes_b, noise_key=(1, 2, 3)).state,
                          exact.run(genes_a, genes_b).state)
    with pytest.raises(ValueError, match='trial_ids must be 5 integers'):
        evaluator.run(genes_a[:5], genes_b[:5], trial_ids=np.arange(4))


def test_kernel_equals_reference_with_another_arena_and_table(rng):
    config = arena_config.ArenaConfig(arena_size=180.0, box_size=24.0, box_start=(90.0, 80.0),
                                      robot_diameter=8.0, start_a=(20.0, 10.0, 0.4),
                                      start_b=(8.0, 30.0, 1.2), max_steps=90)
    table = gait_tables.GaitTable.from_rows(
        [(2.0 + 0.1 * g, 50.0 - 3.3 * g) for g in range(31)], source='test')
    evaluator = BatchEvaluator(config, table)
    genes_a = bench.approach_genes(rng, 300, 'a', config, table)
    genes_b = bench.approach_genes(rng, 300, 'b', config, table)
    result = assert_equal_to_reference(evaluator, genes_a, genes_b, 2)
    assert (result.field('a_pushes') > 0).any()
    assert result.steps.max() <= 90


@pytest.mark.parametrize('case, start_a, start_b', [
    ('diagonal', (125.0, 116.0, math.pi / 4), (116.0, 125.0, math.pi / 4)),
    ('straight', (125.0, 116.0, math.pi / 2), (116.0, 125.0, 0.0)),
    ('joined', (125.0, 116.0, math.radians(110)), (96.0, 134.0, 0.0)),
])
def test_kernel_equals_reference_where_pushers_meet(table, case, start_a,
                                                    start_b):
    """Trials judged on the pushers' final places, not on their walked ends: joint pushes all
    the way to the corner, every joint push cancelled, a partner joining a lone pusher."""
    config = dataclasses.replace(CLASSIC, start_a=start_a, start_b=start_b)
    straight = chromosome([(genes.TURN_STRAIGHT, 31)], [(genes.TURN_STRAIGHT, 31)])
    result = assert_equal_to_reference(BatchEvaluator(config, table), straight[np.newaxis],
                                       straight[np.newaxis], 2)
    joints, pushes = result.field('joint_pushes')[0], result.field('a_pushes')[0]
    if case == 'diagonal':
        assert result.fitness[0] == 15625.0 and joints == result.steps[0] == 36
    elif case == 'straight':
        assert pushes == 0 and result.steps[0] == 200 and result.fitness[0] == 0.0
    else:
        assert joints >= 1 and pushes > joints


def test_deterministic_across_thread_counts_and_batch_splits(evaluator, rng):
    cfg, table = evaluator.config, evaluator.table
    genes_a = bench.approach_genes(rng, 3000, 'a', cfg, table)
    genes_b = bench.approach_genes(rng, 3000, 'b', cfg, table)
    threads = numba.get_num_threads()
    try:
        numba.set_num_threads(1)
        one = evaluator.run(genes_a, genes_b)
        numba.set_num_threads(min(2, numba.config.NUMBA_NUM_THREADS))
        two = evaluator.run(genes_a, genes_b)
    finally:
        numba.set_num_threads(threads)
    assert np.array_equal(one.state, two.state) and np.array_equal(one.fitness, two.fitness)
    for size in (1, 5, 64, 1001):
        parts = [evaluator.evaluate_team(genes_a[i:i + size], genes_b[i:i + size])
                 for i in range(0, 3000 if size > 5 else 40, size)]
        joined = np.concatenate(parts)
        assert np.array_equal(joined, one.fitness[:len(joined)]), size


def test_index_arrays_evaluate_all_pairs_without_copies(evaluator, rng):
    cfg, table = evaluator.config, evaluator.table
    k = 24
    pop_a = bench.approach_genes(rng, k, 'a', cfg, table)
    pop_b = bench.approach_genes(rng, k, 'b', cfg, table)
    index_a, index_b = np.divmod(np.arange(k * k), k)
    paired = evaluator.evaluate_team(pop_a, pop_b, index_a, index_b)
    copied = evaluator.evaluate_team(pop_a[index_a], pop_b[index_b])
    assert paired.dtype == np.float64 and paired.shape == (k * k,)
    assert np.array_equal(paired, copied)
    alpha = evaluator.evaluate_team(pop_a, pop_b[3])          # one partner, broadcast
    assert np.array_equal(alpha, paired.reshape(k, k)[:, 3])
    solo = evaluator.evaluate_solo(pop_b, 'b', index=np.array([5, 5, 0]))
    assert np.array_equal(solo, evaluator.evaluate_solo(pop_b[[5, 5, 0]], robot='b'))


def test_solo_matches_reference_stage_1_and_counts_trials(rng, config, table):
    evaluator = BatchEvaluator(config, table)
    pop = bench.approach_genes(rng, 50, 'b', config, table)
    fitness = evaluator.evaluate_solo(pop, robot='b')
    expected = [model.run_trial(None, g, stage=1, config=config, table=table).fitness
                for g in pop]
    assert fitness.tolist() == expected
    evaluator.evaluate_team(pop, pop)
    assert evaluator.trials == 100


def test_expanded_cycles_follow_the_cycle_controller(rng):
    pop = sparse(rng, bench.random_genes(rng, 300))
    sequence, length = batch.expand_cycles(pop)
    for j in range(len(pop)):
        controller = genes.CycleController(pop[j])
        switch = int(rng.integers(0, 60))
        for t in range(switch):
            n = length[j, genes.APPROACH]
            expected = sequence[j, genes.APPROACH, t % n] if n else 0
            assert controller.next_gait() == expected
        controller.touch_box()
        for t in range(120):
            n = length[j, genes.PUSH]
            expected = sequence[j, genes.PUSH, t % n] if n else 0
            assert controller.next_gait() == expected


def test_kernel_pins_the_papers_facts(evaluator):
    zero = np.zeros(genes.GENOME_SHAPE, np.uint8)
    result = evaluator.run(zero, zero)
    assert result.steps[0] == 200 and result.fitness[0] == 0.0
    straight = chromosome([(genes.TURN_STRAIGHT, 10)])
    result = evaluator.run(straight, None, stage=1)
    # A walks straight along y = 5 from x = 10 and leaves the arena at x > 250: step 49
    assert result.steps[0] == 49
    assert result.field('a_x')[0] == 10.0 + 49 * 5.0 and result.field('a_y')[0] == 5.0


def test_bad_input_is_refused_naming_the_field(evaluator):
    pop = np.zeros((6,) + genes.GENOME_SHAPE, np.uint8)
    bad = pop.copy()
    bad[4, genes.APPROACH, 0, genes.TURN] = 40
    with pytest.raises(ValueError, match=r'genes_a\[4\]\[approach\]\[0\]\.turn = 40 is out of'):
        evaluator.evaluate_team(bad, pop)
    with pytest.raises(ValueError, match=r'genes_b must have shape'):
        evaluator.evaluate_team(pop, pop[:, :, :8])
    with pytest.raises(ValueError, match=r'index_b holds 6, out of range 0\.\.5'):
        evaluator.evaluate_team(pop, pop, np.arange(3), np.array([0, 6, 1]))
    with pytest.raises(ValueError, match='same length'):
        evaluator.evaluate_team(pop, pop, np.arange(3), np.arange(4))
    with pytest.raises(ValueError, match='same number'):
        evaluator.evaluate_team(pop, pop[:4])
    with pytest.raises(ValueError, match=r'index_a must be a 1-D integer array'):
        evaluator.evaluate_team(pop, pop, np.zeros(3), np.arange(3))
    with pytest.raises(ValueError, match='robot'):
        evaluator.evaluate_solo(pop, robot='c')
    with pytest.raises(ValueError, match='stage 1 runs one robot alone'):
        evaluator.run(pop, pop, stage=1)
    with pytest.raises(ValueError, match='stage 2 needs both'):
        evaluator.run(pop, None, stage=2)
