"""The compiled batch evaluator equals the scalar reference, bit for bit, and is deterministic."""
import math

import numba
import numpy as np
import pytest

from servobot_sim import batch, bench, genes, model
from servobot_sim.batch import BatchEvaluator, reference_state


def reference(genes_a, genes_b, stage, config, table):
    """Final state, steps and fitness of one trial run by the scalar reference model."""
    m = model.ArenaModel(config, table, genes_a, genes_b, stage)
    while not m.finished:
        m.advance()
    return reference_state(m), m.steps, m.fitness()


def sparse(rng, genes_):
    """Many zero-repetition genes (and some all-zero cycles): the controller's skip paths."""
    out = genes_.copy()
    out[..., genes.REPETITIONS][rng.random(out.shape[:-1]) < 0.6] = 0
    out[rng.random(len(out)) < 0.1, genes.PUSH, :, genes.REPETITIONS] = 0
    return out


def assert_equal_to_reference(evaluator, genes_a, genes_b, stage):
    result = evaluator.run(genes_a, genes_b, stage=stage)
    n = len(genes_a if genes_a is not None else genes_b)
    for i in range(n):
        a = None if genes_a is None else genes_a[i]
        b = None if genes_b is None else genes_b[i]
        state, steps, fitness = reference(a, b, stage, evaluator.config, evaluator.table)
        assert result.steps[i] == steps, i
        assert result.fitness[i] == fitness, i
        assert np.array_equal(result.state[i], state), (i, result.state[i] - state)
    return result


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


def test_kernel_equals_reference_with_another_arena_and_table(rng):
    config = model.ArenaConfig(arena_size=180.0, box_size=24.0, box_start=(90.0, 80.0),
                               robot_diameter=8.0, start_a=(20.0, 10.0, 0.4),
                               start_b=(8.0, 30.0, 1.2), max_steps=90)
    table = model.GaitTable.from_rows(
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
def test_kernel_equals_reference_where_pushers_meet(table, make_chromosome, case, start_a,
                                                    start_b):
    """Trials judged on the pushers' final places, not on their walked ends: joint pushes all
    the way to the corner, every joint push cancelled, a partner joining a lone pusher."""
    config = model.ArenaConfig(start_a=start_a, start_b=start_b)
    straight = make_chromosome([(genes.TURN_STRAIGHT, 31)], [(genes.TURN_STRAIGHT, 31)])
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


def test_kernel_pins_the_papers_facts(evaluator, make_chromosome):
    zero = np.zeros(genes.GENOME_SHAPE, np.uint8)
    result = evaluator.run(zero, zero)
    assert result.steps[0] == 200 and result.fitness[0] == 0.0
    straight = make_chromosome([(genes.TURN_STRAIGHT, 10)])
    result = evaluator.run(straight, None, stage=1)
    # A walks straight along y = 5 from x = 10 and leaves the arena at x > 250: step 49
    assert result.steps[0] == 49
    assert result.field('a_x')[0] == 10.0 + 49 * 5.0 and result.field('a_y')[0] == 5.0


def test_bad_input_is_refused_naming_the_field(evaluator, make_chromosome):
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
