"""Partner schemes: trial counts (counted by the evaluator), alpha selection, elite teams."""
import numpy as np
import pytest

from pal_evolver import config, schemes
from servobot_sim.genes import PUSH, TURN


def rng(seed=0):
    return np.random.Generator(np.random.PCG64(seed))


def population(k, offset=0):
    """k chromosomes whose push cycle's first turn is their id (offset + index)."""
    genes = np.zeros((k, 2, 9, 2), dtype=np.uint8)
    genes[:, PUSH, 0, TURN] = np.arange(k) + offset
    return genes


class MatrixEvaluator:
    """Team fitness = matrix[id_a, id_b], ids read from the chromosomes; counts trials."""

    def __init__(self, matrix):
        self.matrix = np.asarray(matrix, dtype=float)
        self.trials = 0
        self.batches = []

    def evaluate_team(self, genes_a, genes_b, index_a=None, index_b=None):
        if index_a is not None:
            genes_a, genes_b = genes_a[index_a], genes_b[index_b]
        ids_a, ids_b = genes_a[:, PUSH, 0, TURN], genes_b[:, PUSH, 0, TURN]
        self.trials += len(ids_a)
        self.batches.append(len(ids_a))
        return self.matrix[ids_a, ids_b]


def cfg(**over):
    c = config.default_config()
    c.update(over)
    return config.validate(c)


# A hand-made score matrix where mean and max credit choose different alphas.
#   rows (A): means 6.67, 2.67, 5.33 -> A0; maxima 8, 7, 12 -> A2.
#   columns (B): means 6, 6.33, 2.33 -> B1; maxima 12, 8, 6 -> B0.
MATRIX = [[6.0, 8.0, 6.0],
          [0.0, 7.0, 1.0],
          [12.0, 4.0, 0.0]]


@pytest.mark.parametrize('credit, alpha_a, alpha_b', [('mean', 0, 1), ('max', 2, 0)])
def test_alpha_selection_on_a_hand_made_matrix(credit, alpha_a, alpha_b):
    ev = MatrixEvaluator(MATRIX)
    scheme = schemes.make_scheme(cfg(scheme='pal', population_size=3, **{'pal.credit': credit}))
    genes = population(3)
    e = scheme.evaluate(ev, rng(), 0, genes, genes)
    m = np.array(MATRIX)
    reduce = np.mean if credit == 'mean' else np.max
    np.testing.assert_allclose(e.fitness_a, reduce(m, axis=1))
    np.testing.assert_allclose(e.fitness_b, reduce(m, axis=0))
    assert e.punctuated and (e.alpha_a, e.alpha_b) == (alpha_a, alpha_b)
    assert e.elite_fitness == 12.0 and (e.elite_id_a, e.elite_id_b) == (2, 0)
    # Between punctuated generations everyone meets the other side's alpha.
    e1 = scheme.evaluate(ev, rng(), 1, genes, genes)
    assert not e1.punctuated
    np.testing.assert_allclose(e1.fitness_a, m[:, alpha_b])
    np.testing.assert_allclose(e1.fitness_b, m[alpha_a, :])
    assert (e1.alpha_a, e1.alpha_b) == (alpha_a, alpha_b)
    assert e1.elite_fitness == max(m[:, alpha_b].max(), m[alpha_a, :].max())


def test_pal_trials_k_squared_at_punctuated_generations_and_2k_otherwise():
    k, period = 6, 4
    matrix = rng(1).random((32, 32)) * 100
    ev = MatrixEvaluator(matrix)
    scheme = schemes.make_scheme(cfg(scheme='pal', population_size=k,
                                     **{'pal.period': period}))
    genes = population(k)
    for g in range(13):
        before = ev.trials
        e = scheme.evaluate(ev, rng(g), g, genes, genes[::-1].copy())
        counted = ev.trials - before
        assert counted == e.trials == (k * k if g % period == 0 else 2 * k), g
        assert e.punctuated == (g % period == 0)
        assert len(ev.batches) == g + 1      # one evaluator call per generation


def test_pal_alpha_that_left_the_population_is_still_the_partner():
    ev = MatrixEvaluator(MATRIX)
    scheme = schemes.make_scheme(cfg(scheme='pal', population_size=3))
    genes = population(3)
    scheme.evaluate(ev, rng(), 0, genes, genes)      # alphas A0, B1 (mean)
    newcomers = population(3, offset=0)
    newcomers[:, PUSH, 0, TURN] = [1, 2, 2]           # A0 and B... gone from the populations
    e = scheme.evaluate(ev, rng(), 1, newcomers, newcomers)
    m = np.array(MATRIX)
    np.testing.assert_allclose(e.fitness_a, m[[1, 2, 2], 1])
    np.testing.assert_allclose(e.fitness_b, m[0, [1, 2, 2]])
    assert e.alpha_a == -1 and e.alpha_b == 0         # B1 is now at index 0


@pytest.mark.parametrize('sample', [2, 5])
def test_pal_sampled_trials_and_credit(sample):
    k = 7
    matrix = rng(2).random((32, 32)) * 10
    ev = MatrixEvaluator(matrix)
    scheme = schemes.make_scheme(cfg(scheme='pal-sampled', population_size=k,
                                     **{'pal.sample_size': sample, 'pal.period': 3}))
    genes_a, genes_b = population(k), population(k, offset=10)
    r = rng(5)
    e = scheme.evaluate(ev, r, 0, genes_a, genes_b)
    assert e.punctuated and e.trials == ev.trials == 2 * k * sample
    # Reproduce the samples from the same generator state: credit is the row/column mean.
    r2 = rng(5)
    sample_b, sample_a = r2.choice(k, sample, replace=False), r2.choice(k, sample, replace=False)
    m = matrix[:k][:, 10:10 + k]
    np.testing.assert_allclose(e.fitness_a, m[:, sample_b].mean(axis=1))
    np.testing.assert_allclose(e.fitness_b, m[sample_a, :].mean(axis=0))
    assert e.alpha_a == int(np.argmax(e.fitness_a))
    e1 = scheme.evaluate(ev, r, 1, genes_a, genes_b)
    assert not e1.punctuated and e1.trials == 2 * k


def test_cca_partner_is_the_previous_generations_best():
    k = 3
    ev = MatrixEvaluator(MATRIX)
    scheme = schemes.make_scheme(cfg(scheme='cca', population_size=k))
    genes = population(k)
    e0 = scheme.evaluate(ev, rng(1), 0, genes, genes)
    assert e0.trials == 2 * k and (e0.alpha_a, e0.alpha_b) == (-1, -1)
    best_a, best_b = int(np.argmax(e0.fitness_a)), int(np.argmax(e0.fitness_b))
    e1 = scheme.evaluate(ev, rng(2), 1, genes, genes)
    m = np.array(MATRIX)
    np.testing.assert_allclose(e1.fitness_a, m[:, best_b])
    np.testing.assert_allclose(e1.fitness_b, m[best_a, :])
    assert (e1.alpha_a, e1.alpha_b) == (best_a, best_b) and ev.trials == 4 * k


def test_random_and_single_trial_counts():
    k = 5
    matrix = rng(3).random((32, 32))
    for name, per_generation in (('random', 2 * k), ('single', k)):
        ev = MatrixEvaluator(matrix)
        scheme = schemes.make_scheme(cfg(scheme=name, population_size=k))
        for g in range(4):
            e = scheme.evaluate(ev, rng(g), g, population(k), population(k, 8))
            assert e.trials == per_generation and (e.alpha_a, e.alpha_b) == (-1, -1)
        assert ev.trials == 4 * per_generation
    # single: individual i is the team (A_i, B_i)
    e = scheme.evaluate(MatrixEvaluator(matrix), rng(), 0, population(k), population(k, 8))
    np.testing.assert_allclose(e.fitness_a, matrix[np.arange(k), np.arange(k) + 8])
    assert e.fitness_b is e.fitness_a


def test_elite_team_is_the_best_evaluated_pair():
    matrix = rng(4).random((32, 32)) * 1000
    k = 8
    for name in schemes.SCHEMES:
        ev = MatrixEvaluator(matrix)
        scheme = schemes.make_scheme(cfg(scheme=name, population_size=k,
                                         **{'pal.sample_size': 3}))
        a, b = population(k), population(k, 16)
        e = scheme.evaluate(ev, rng(), 0, a, b)
        ia, ib = e.elite_a[PUSH, 0, TURN], e.elite_b[PUSH, 0, TURN]
        assert e.elite_fitness == matrix[ia, ib]
        if name == 'pal':
            assert e.elite_fitness == matrix[:k, 16:16 + k].max()


def test_scheme_state_round_trip():
    ev = MatrixEvaluator(MATRIX)
    for name in ('pal', 'pal-sampled', 'cca'):
        c = cfg(scheme=name, population_size=3, **{'pal.sample_size': 2})
        s = schemes.make_scheme(c)
        s.evaluate(ev, rng(), 0, population(3), population(3))
        t = schemes.make_scheme(c)
        t.restore(s.state())
        r1, r2 = rng(9), rng(9)
        e1 = s.evaluate(ev, r1, 1, population(3), population(3))
        e2 = t.evaluate(ev, r2, 1, population(3), population(3))
        np.testing.assert_array_equal(e1.fitness_a, e2.fitness_a)
        np.testing.assert_array_equal(e1.fitness_b, e2.fitness_b)
