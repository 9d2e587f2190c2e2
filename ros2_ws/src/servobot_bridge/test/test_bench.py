"""The benchmark's own arithmetic and its pty floor (figures themselves are not asserted)."""
import numpy as np

from servobot_bridge import bench


def test_jitter_is_the_period_deviation_from_25_ms():
    deviation = bench.jitter_ms([0.0, 0.025, 0.051, 0.0755, 0.1255])
    assert np.allclose(deviation, [0.0, 1.0, 0.5, 25.0])


def test_pty_floor_measures_every_period():
    floor = bench.pty_floor(8, period=0.01)
    assert floor.shape == (8,) and np.all(floor >= 0)
