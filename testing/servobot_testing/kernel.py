"""The kernel's equality to the scalar reference, trial by trial: the check test_batch.py and
test_speed.py share."""
import numpy as np

from servobot_sim import genes, model
from servobot_sim.batch import reference_state

NOISE_KEY = (11, 2, 37)


def reference(genes_a, genes_b, stage, config, table, noise_key=None):
    """Final state, steps and fitness of one trial run by the scalar reference model."""
    m = model.ArenaModel(config, table, genes_a, genes_b, stage, noise_key=noise_key)
    while not m.finished:
        m.advance()
    return reference_state(m), m.steps, m.fitness()


def sparse(rng, genes_):
    """Many zero-repetition genes (and some all-zero cycles): the controller's skip paths."""
    out = genes_.copy()
    out[..., genes.REPETITIONS][rng.random(out.shape[:-1]) < 0.6] = 0
    out[rng.random(len(out)) < 0.1, genes.PUSH, :, genes.REPETITIONS] = 0
    return out


def assert_equal_to_reference(evaluator, genes_a, genes_b, stage, noise_key=None):
    result = evaluator.run(genes_a, genes_b, stage=stage, noise_key=noise_key)
    n = len(genes_a if genes_a is not None else genes_b)
    for i in range(n):
        a = None if genes_a is None else genes_a[i]
        b = None if genes_b is None else genes_b[i]
        key = None if noise_key is None else (*noise_key, i)
        state, steps, fitness = reference(a, b, stage, evaluator.config, evaluator.tables, key)
        assert result.steps[i] == steps, i
        assert result.fitness[i] == fitness, i
        assert np.array_equal(result.state[i], state), (i, result.state[i] - state)
    return result
