"""The overhead tracker's view of the lab: poses as a camera tracker reports them, with seeded
noise and a latency. Not the world (lab.py): what is seen of it. No rclpy.
"""
import numpy as np

from . import leg_model
from .lab_config import check_finite


class Tracker:
    """What an overhead camera tracker reports: each entity's pose as captured, with Gaussian
    noise (sd `noise` units on x and y, `heading_noise` radians) and delivered `latency` s after
    capture. Both off by default: the lab's true poses, at once. Seeded, so runs repeat."""

    def __init__(self, noise=0.0, heading_noise=0.0, latency=0.0, seed=0):
        self.noise = _range(noise, 'tracker_noise', 0.0, 50.0)
        self.heading_noise = _range(heading_noise, 'tracker_heading_noise', 0.0, 1.0)
        self.latency = _range(latency, 'tracker_latency', 0.0, 5.0)
        self.rng = np.random.default_rng(leg_model.check_seed(seed, 'tracker_seed'))
        self._pending = []   # (release time, name, capture time, pose)

    def capture(self, t_now, captures):
        """captures: {name: (t_capture, (x, y, heading))}; returns {name: (t_capture, pose)}
        released by now (the newest of each name)."""
        for name, (t_capture, pose) in captures.items():
            x, y, heading = pose
            if self.noise:
                x += float(self.rng.normal(0.0, self.noise))
                y += float(self.rng.normal(0.0, self.noise))
            if self.heading_noise and name != 'box':
                heading += float(self.rng.normal(0.0, self.heading_noise))
            self._pending.append((t_capture + self.latency, name, t_capture, (x, y, heading)))
        released, keep = {}, []
        for item in self._pending:
            if item[0] <= t_now:
                released[item[1]] = (item[2], item[3])
            else:
                keep.append(item)
        self._pending = keep
        return released


def _range(value, field, low, high):
    value = check_finite(value, field)
    if not low <= value <= high:
        raise ValueError(f'{field} = {value:g} is out of range {low:g}..{high:g}')
    return value
