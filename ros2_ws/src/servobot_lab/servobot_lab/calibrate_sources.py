"""The sources of calibrate's poses over ROS (plain Python: each drives calibrate_node's
CalibrateNode through its methods, so tests drive them with a stand-in node):

- TrackerSource: through the bridge, the pose at each cycle boundary interpolated from the
  tracker's samples (`interpolate`);
- FastSource: the virtual lab's lab/run_gaits, no bridge;
- ManualSource: through the bridge, poses typed at prompts (a tape measure).
"""
import bisect
import math

from servobot_sim.poses import cycle_motion, wrap_angle

from . import calibrate

SETTLE_S = 0.5         # rest before each run: every servo has arrived (0.32 s for 90 deg)
TRACKER_GAP_S = 0.25   # two tracker samples further apart than this cannot place a boundary


def interpolate(samples, t, gap=TRACKER_GAP_S):
    """The pose (x, y, heading) at time t from samples [(t, x, y, heading)] sorted by t."""
    times = [s[0] for s in samples]
    i = bisect.bisect_left(times, t)
    if i < len(samples) and samples[i][0] == t:
        return samples[i][1:]
    if i == 0 or i == len(samples):
        raise RuntimeError(f'no tracker pose around t = {t:.3f} (samples from '
                           f'{times[0] if times else float("nan"):.3f} to '
                           f'{times[-1] if times else float("nan"):.3f})')
    (t0, x0, y0, h0), (t1, x1, y1, h1) = samples[i - 1], samples[i]
    if t1 - t0 > gap:
        raise RuntimeError(f'the tracker was silent for {t1 - t0:.2f} s around a gait cycle '
                           f'boundary (t = {t:.3f}); more than {gap} s cannot be bridged')
    f = (t - t0) / (t1 - t0)
    dh = wrap_angle(h1 - h0)
    return x0 + f * (x1 - x0), y0 + f * (y1 - y0), h0 + f * dh


class TrackerSource(calibrate.Source):
    """Through the bridge, poses from the tracker topic."""

    def __init__(self, node, lab):
        self.node = node
        self.lab = lab
        self.ready = False
        self.name = f'tracker {node.pose_topic} via stamp_bridge'
        if lab:
            self.name += ', placed by lab/place'

    def reposition(self, gait, repetition):
        if not self.ready:   # the bridge and the tracker are up before anyone is asked a thing
            self.node.wait_idle()
            self.node.spin_until(lambda: self.node.poses, self.node.timeout,
                                 f'tracker poses on {self.node.pose_topic}')
            self.ready = True
        if self.lab:
            self.node.place()
            self.node.spin_for(SETTLE_S)
        elif repetition == 0:
            self.node.prompt(f'gait {gait}: put robot {self.node.robot} back at its start mark '
                             '(with room ahead), then press Enter')

    def poses(self, sequence):
        return self.node.poses_at(self.node.run_gait_sequence(sequence))


class FastSource(calibrate.Source):
    """The virtual lab's lab/run_gaits: no bridge, faster than real time."""

    name = 'virtual lab lab/run_gaits'

    def __init__(self, node):
        self.node = node

    def reposition(self, gait, repetition):
        self.node.place()

    def poses(self, sequence):
        return self.node.run_in_lab(sequence)


def read_pose(node, what):
    """x, y (cm = arena units) and heading (degrees) typed by the user, as (x, y, rad)."""
    while True:
        text = node.prompt(f"{what}: type the robot's pose as x_cm, y_cm, heading_deg "
                           '(heading counter-clockwise from your +x mark)')
        try:
            x, y, heading = (float(v) for v in text.replace(' ', '').split(','))
            if not all(math.isfinite(v) for v in (x, y, heading)):
                raise ValueError
        except ValueError:
            print(f'  {text!r} is not three numbers x_cm, y_cm, heading_deg; again', flush=True)
            continue
        return x, y, math.radians(heading)


class ManualSource(calibrate.Source):
    """Through the bridge, poses typed at prompts (a tape measure and a protractor)."""

    name = 'tape measure via stamp_bridge'
    per_repetition = True

    def __init__(self, node):
        self.node = node
        self.leads = {}   # (gait, cycles) -> (rest, end) of its run from rest

    def run(self, gait, cycles):
        self.node.wait_idle()   # the bridge is up, and the robot rests, before it is measured
        rest = read_pose(self.node, f'gait {gait}: the robot stands at rest')
        self.node.run_gait_command(gait, 1)
        first = read_pose(self.node, f'gait {gait}: after one cycle')
        self.node.run_gait_command(gait, cycles)
        after = read_pose(self.node, f'gait {gait}: after {cycles} more cycles')
        return (cycle_motion(rest, first),
                [calibrate.steady_from_endpoints(rest, first, after, cycles)])

    def poses(self, sequence):
        raise NotImplementedError('a tape measure reads only the poses run_sequence asks for')

    def run_sequence(self, sequence, measured):
        """A tape measure cannot read a pose while the robot walks, and a robot that stops is
        at rest again. So each measured cycle of gait q after its lead (LEAD_CYCLES of gait p)
        takes two runs from the same rest pose: the lead alone, and the lead with q; q's cycle
        is the difference (calibrate.last_cycle). The lead's run is read once per p."""
        cycles = calibrate.expand(sequence)
        out = []
        for k in measured:
            lead = cycles[k - calibrate.LEAD_CYCLES:k]
            key = (lead[0], len(lead))
            if key not in self.leads:
                self.leads[key] = self._run_from_rest([key])
            both = self._run_from_rest([key, (cycles[k], 1)])
            out.append(calibrate.last_cycle(self.leads[key], both))
        return out

    def _run_from_rest(self, sequence):
        """(rest, end) poses of one run of `sequence` from rest, as typed."""
        label = f'run {calibrate.describe(sequence)}'
        self.node.wait_idle()
        rest = read_pose(self.node, f'{label}: put the robot at its start mark; it stands at '
                         'rest')
        self.node.run_gait_sequence(sequence)
        return rest, read_pose(self.node, f'{label}: after the run')
