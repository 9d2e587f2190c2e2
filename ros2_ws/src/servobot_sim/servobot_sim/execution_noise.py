"""Execution noise: each gait cycle's distance, turn and lateral are drawn from NOISE_LEVELS
equiprobable levels of a normal distribution (8 bits of one 32-bit hash each), keyed by
(seed, stream, generation, trial). The hash itself is a kernel helper (kernel_helpers.py), as
numba compiles it. No numba, no rclpy.
"""
import math
import statistics

import numpy as np

from .kernel_helpers import MASK32

NOISE_BITS = 8
NOISE_LEVELS = 1 << NOISE_BITS
NOISE_MASK = NOISE_LEVELS - 1


def normal_levels(levels=NOISE_LEVELS):
    """The equiprobable standard-normal levels execution noise draws from (variance 1)."""
    normal = statistics.NormalDist()
    z = np.array([normal.inv_cdf((i + 0.5) / levels) for i in range(levels)])
    z = (z - z[::-1]) / 2.0              # exactly symmetric, mean 0
    return z / math.sqrt(float(np.mean(z * z)))


def noise_on(noise, tables):
    """True if execution noise `noise` draws anything from these tables (a spread to scale)."""
    return float(noise) > 0.0 and any(t.has_spread for t in tables)



def check_noise_key(key, field='noise_key'):
    """(seed, stream, generation, trial) as Python ints, each in 0..2^32 - 1."""
    if isinstance(key, (str, bytes)) or not hasattr(key, '__len__') or len(key) != 4:
        raise ValueError(f'{field} must be (seed, stream, generation, trial), got {key!r}')
    out = []
    for value, name in zip(key, ('seed', 'stream', 'generation', 'trial')):
        if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)) \
                or not 0 <= value <= MASK32:
            raise ValueError(f'{field}.{name} must be an integer in 0..{MASK32}, got {value!r}')
        out.append(int(value))
    return tuple(out)
