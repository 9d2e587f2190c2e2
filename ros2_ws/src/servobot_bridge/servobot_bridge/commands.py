"""What the bridge sends on each pulse: a gait command's frames, a run's, else stand-still (pure).

doc/bridge.md, "Commands and runs", gives the rules the Commander implements: gait commands (by
servobot_sim.gait_command's rule), arming and starting trials and streams, the schedule of a
run's gait cycles and the re-alignment to it within ALIGN_TOLERANCE_PULSES, stop and e-stop.

Time is passed in (`now`, time.monotonic seconds) so tests drive it without waiting. Thread-safe:
the executor calls the commands, the serial thread calls next_frame().
"""
from dataclasses import dataclass
import math
import threading

import numpy as np

from servobot_sim import gait_command, genes

from .frames import PULSES_PER_CYCLE
from .protocol import PULSE_PERIOD

COMMAND_TIMEOUT_MIN = 0.1
COMMAND_TIMEOUT_MAX = 3600.0
MAX_STEPS_DEFAULT = 200          # the paper's trial: 200 steps (gait cycles)
MAX_STEPS_LIMIT = 100000
START_AHEAD_MAX = 60.0           # s: how far ahead a start time may lie
ALIGN_TOLERANCE_PULSES = 4       # a gait cycle starts at most this late (100 ms at 25 ms)
DEBOUNCE_MAX = 10
# what the robot does after run_gait(), in the words of the bridge's log
GAIT_OUTCOMES = {gait_command.START: 'starts now', gait_command.KEEP: 'keeps its place',
                 gait_command.NEXT: 'follows the running gait cycle',
                 gait_command.STOP: 'stands now'}


def check_command_timeout(value, field: str = 'command_timeout') -> float:
    """Seconds; a finite number in 0.1..3600, else ValueError naming the field and range."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f'{field} must be a number of seconds in '
                         f'{COMMAND_TIMEOUT_MIN:g}..{COMMAND_TIMEOUT_MAX:g}, got {value!r}')
    value = float(value)
    if not math.isfinite(value) or not COMMAND_TIMEOUT_MIN <= value <= COMMAND_TIMEOUT_MAX:
        raise ValueError(f'{field} = {value!r} is out of range '
                         f'{COMMAND_TIMEOUT_MIN:g}..{COMMAND_TIMEOUT_MAX:g} s')
    return value


def check_max_steps(value, field: str = 'max_steps') -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) \
            or not 1 <= value <= MAX_STEPS_LIMIT:
        raise ValueError(f'{field} = {value!r} is out of range 1..{MAX_STEPS_LIMIT} '
                         '(gait cycles)')
    return int(value)


def check_debounce(value, field: str = 'bumper_debounce') -> int:
    if isinstance(value, bool) or not isinstance(value, int) or not 1 <= value <= DEBOUNCE_MAX:
        raise ValueError(f'{field} = {value!r} is out of range 1..{DEBOUNCE_MAX} (statuses)')
    return value


@dataclass(frozen=True)
class CycleStart:
    """A gait cycle of a run that started (or was skipped): what deploy measures offsets with."""
    run: int
    step: int              # gait cycle index in the run, 0 = the first
    gait: int
    cycle: int             # genes.APPROACH, genes.PUSH or genes.REGAIN
    scheduled: float       # monotonic time it was due
    offset_pulses: int     # how late it started, in pulses (0 = on schedule)
    dropped_pulses: int    # frames dropped in the previous cycle to make up lag
    skipped: bool          # the robot was too late: this cycle was skipped, standing
    last: bool             # the trial's last gait cycle


@dataclass(frozen=True)
class Frame:
    """One activation to send: servo bits, its pulse within the gait cycle, and the gait index."""
    servos: int
    pulse: int
    gait: int
    source: str = 'idle'   # 'idle', 'gait', 'run', 'waiting' (for a start time) or 'shutdown'
    cycle_starts: tuple = ()   # CycleStart of the run cycles that begin with this frame


class Debounce:
    """A contact switch as the controller sees it: closed after `n` closed samples in a row."""

    def __init__(self, n: int = 2):
        self.n = check_debounce(n)
        self.count = 0
        self.closed = False

    def sample(self, closed: bool) -> bool:
        """Feed one sample; True when the debounced state changed."""
        self.count = self.count + 1 if closed else 0
        state = self.count >= self.n
        changed = state != self.closed
        self.closed = state
        return changed


@dataclass
class _Run:
    """A running (or scheduled) chromosome."""
    run: int
    kind: str                  # 'trial' or 'stream'
    genes: np.ndarray
    ident: int
    controller: genes.CycleController
    start: float               # monotonic time of slot 0
    max_steps: int             # trial length; 0 for a stream
    position: int = 0          # pulse slots the run has used since start
    step: int = 0              # gait cycles started or skipped
    dropped: int = 0           # frames dropped in the current cycle
    dropped_total: int = 0
    skipped_total: int = 0
    worst_offset: int = 0
    started: bool = False


class Commander:
    """Chooses the frame of every pulse."""

    def __init__(self, gait_table, command_timeout: float = 2.0, period: float = PULSE_PERIOD,
                 max_steps: int = MAX_STEPS_DEFAULT, bumper_debounce: int = 2):
        self.gaits = gait_table
        self.command_timeout = check_command_timeout(command_timeout)
        if not 0.001 <= period <= 1.0:
            raise ValueError(f'period = {period!r} is out of range 0.001..1 s')
        self.period = float(period)
        self.max_steps = check_max_steps(max_steps)
        self._lock = threading.Lock()
        self._gait = gait_command.GaitCommandRule()
        self._mode = 'idle'        # 'idle', 'gait' or 'run'
        self._run = None
        self._runs = 0
        self._armed = None         # (genes, kind, ident, source) from the topics
        self._lease_end = 0.0
        self._estop = False
        self._bumper = Debounce(bumper_debounce)
        self._turn = genes.TURN_STAND_STILL
        self._frames = self.gaits.cycle(genes.TURN_STAND_STILL)
        self._pulse = 0
        self._source = 'idle'
        self._pending_starts = ()
        self.last_stop_reason = ''
        self.stops = 0
        self.last_finish = ''
        self.finished_runs = 0

    # --- settings (executor thread)
    def set_command_timeout(self, value):
        with self._lock:
            self.command_timeout = check_command_timeout(value)

    def set_max_steps(self, value):
        with self._lock:
            self.max_steps = check_max_steps(value)

    # --- direct commands
    def run_gait(self, turn, repetitions, now: float, speed=0) -> str:
        """A GaitCommand (gait `turn` at speed level `speed`), by servobot_sim.gait_command's
        rule; returns its outcome (ValueError).

        While the e-stop is engaged a command other than repetitions 0 is refused (ValueError).
        """
        with self._lock:
            standing = self._mode == 'idle' or self._source == 'waiting'
            running = None if standing else self._turn
            if self._estop and repetitions != 0:
                genes.check_turn(turn, 'gait_command.turn')
                genes.check_repetitions(repetitions, 'gait_command.repetitions')
                genes.check_speed(speed, 'gait_command.speed')
                raise ValueError('e-stop engaged: gait_command refused until /estop is released')
            outcome = self._gait.command(turn, repetitions, running, speed=speed)
            if outcome == gait_command.STOP:
                self._stop('cancelled by a gait command with 0 repetitions')
            elif outcome == gait_command.START:
                self._end_run('replaced by a gait command')
                self._mode = 'gait'
                self._start_cycle(self._gait.next_cycle(), 'gait')
            return outcome

    def stop(self, reason: str = 'stopped'):
        """Stand at the next pulse: drop the gait command and the run (the armed one stays)."""
        with self._lock:
            self._stop(reason)

    def estop(self, engaged: bool, reason: str = 'e-stop') -> bool:
        """Engage (stand at once, refuse commands) or release the e-stop; True if it changed."""
        with self._lock:
            changed = bool(engaged) != self._estop
            self._estop = bool(engaged)
            if engaged:
                self._stop(reason)
            return changed

    @property
    def estopped(self) -> bool:
        return self._estop

    # --- arming and runs
    def arm(self, chromosome, kind: str, ident: int, source: str, now: float) -> str:
        """A Team ('trial') or Chromosome ('stream') from a topic: arm it, never start it.

        Returns 'armed', 'renewed' (the running stream's chromosome again: its lease) or
        'same' (already armed). ValueError if the chromosome is invalid.
        """
        chromosome = self._check_genes(chromosome, source)
        with self._lock:
            run = self._run
            if run is not None and run.kind == 'stream' and kind == 'stream' \
                    and np.array_equal(run.genes, chromosome):
                self._lease_end = now + self.command_timeout
                return 'renewed'
            if self._armed is not None and self._armed[1] == kind \
                    and np.array_equal(self._armed[0], chromosome):
                return 'same'
            self._armed = (chromosome.copy(), kind, int(ident), source)
            return 'armed'

    @property
    def armed(self):
        """(kind, id, source) of the armed chromosome, or None."""
        with self._lock:
            return None if self._armed is None else self._armed[1:]

    def start(self, now: float, start: float = None, max_steps: int = None, chromosome=None,
              ident: int = 0) -> dict:
        """Start a run: the armed chromosome, or `chromosome` (a trial); ValueError if refused.

        `start` (monotonic) is when its first gait cycle begins: at most START_AHEAD_MAX s ahead,
        not more than half a pulse in the past; None = one pulse from now. `max_steps` (gait
        cycles, trials only) defaults to the max_steps setting. Any gait command or run stops;
        the robot stands until `start`. Returns {'run', 'kind', 'start', 'max_steps', 'id'}.
        """
        if chromosome is not None:
            chromosome = self._check_genes(chromosome, 'start.chromosome')
        if max_steps is not None:
            max_steps = check_max_steps(max_steps, 'start.max_steps')
        with self._lock:
            if self._estop:
                raise ValueError('e-stop engaged: release /estop before starting a run')
            if chromosome is not None:
                kind, source = 'trial', 'start request'
            elif self._armed is None:
                raise ValueError('nothing is armed: publish a team or chromosome first, or give '
                                 'one in the request')
            else:
                chromosome, kind, ident, source = self._armed
            start = now + self.period if start is None else float(start)
            if not math.isfinite(start) or start < now - self.period / 2:
                raise ValueError(f'start_time is {now - start:.3f} s in the past; at most half a '
                                 f'pulse ({self.period * 500.0:.1f} ms) past, or zero for one '
                                 'pulse from now')
            if start > now + START_AHEAD_MAX:
                raise ValueError(f'start_time is {start - now:.1f} s ahead; at most '
                                 f'{START_AHEAD_MAX:g} s')
            steps = 0 if kind == 'stream' else (max_steps or self.max_steps)
            self._stop('replaced by a new run')
            self._runs += 1
            self._run = _Run(self._runs, kind, chromosome.copy(), int(ident),
                             genes.CycleController(chromosome), start, steps)
            self._lease_end = now + self.command_timeout
            self._mode = 'run'
            self._start_cycle(genes.TURN_STAND_STILL, 'waiting')
            return {'run': self._runs, 'kind': kind, 'start': start, 'max_steps': steps,
                    'id': int(ident), 'source': source}

    def box_contact(self, contact: bool, now: float):
        """A box contact from a tracker (box_contact topic): True starts the push cycle."""
        with self._lock:
            if contact and self._run is not None:
                self._run.controller.touch_box()

    def bumper(self, closed: bool, now: float) -> bool:
        """One bumper sample (every status); True when the debounced state changed.

        Closed: the push cycle starts with the next gait cycle. No lease is renewed.
        """
        with self._lock:
            changed = self._bumper.sample(bool(closed))
            if self._bumper.closed and self._run is not None:
                self._run.controller.touch_box()
            return changed

    @property
    def bumper_closed(self) -> bool:
        return self._bumper.closed

    # --- the serial thread
    def next_frame(self, now: float) -> Frame:
        with self._lock:
            run = self._run
            if run is not None and run.kind == 'stream' and now > self._lease_end:
                self._stop(f'command timeout: chromosome {run.ident} not received for '
                           f'{self.command_timeout:g} s')
            if self._run is not None:
                return self._run_frame(self._run, now)
            if self._pulse >= PULSES_PER_CYCLE:
                self._next_cycle()
            return self._plain_frame()

    def status(self) -> dict:
        with self._lock:
            status = {'mode': self._mode, 'gait': self._turn, 'pulse': self._pulse,
                      'estop': self._estop, 'bumper': self._bumper.closed}
            if self._mode == 'gait':
                status['cycles_left'] = self._gait.cycles_left
            if self._armed is not None:
                status['armed'] = f'{self._armed[1]} {self._armed[2]} ({self._armed[3]})'
            run = self._run
            if run is not None:
                status.update(run=run.run, run_kind=run.kind, run_id=run.ident, step=run.step,
                              max_steps=run.max_steps, cycle=genes.REGAIN_CYCLE_NAMES[
                                  run.controller.cycle], gene=run.controller.current_gene,
                              dropped_pulses=run.dropped_total, skipped_cycles=run.skipped_total,
                              worst_offset_pulses=run.worst_offset)
            return status

    # --- internals (lock held)
    def _check_genes(self, chromosome, field):
        chromosome = genes.validate_genes(chromosome, field)
        layout = genes.layout_of(chromosome)
        if chromosome.shape != layout.shape:
            raise ValueError(f'{field} must have shape {layout.shape}, '
                             f'got {chromosome.shape}')
        return chromosome

    def _stop(self, reason):
        if self._mode != 'idle' or self._run is not None:
            self.stops += 1
            self.last_stop_reason = reason
        self._gait.clear()
        self._run = None
        self._mode = 'idle'
        self._start_cycle(genes.TURN_STAND_STILL, 'idle')

    def _end_run(self, reason):
        if self._run is not None:
            self.stops += 1
            self.last_stop_reason = f'run {self._run.run} ({self._run.kind}) {reason}'
            self._run = None

    def _start_cycle(self, turn, source):
        self._turn = turn
        self._frames = self.gaits.cycle(turn)
        self._pulse = 0
        self._source = source

    def _next_cycle(self):
        """A gait-cycle boundary outside runs: the gait command's next cycle, or stand still."""
        turn = self._gait.next_cycle()
        if turn is not None:
            self._mode = 'gait'
            self._start_cycle(turn, 'gait')
        else:
            self._mode = 'idle'
            self._start_cycle(genes.TURN_STAND_STILL, 'idle')

    def _plain_frame(self, starts=()):
        frame = Frame(self._frames[self._pulse], self._pulse, self._turn, self._source, starts)
        self._pulse += 1
        return frame

    def _run_frame(self, run, now):
        """The frame of a run for the slot at `now`, re-aligning to the run's schedule."""
        slot = round((now - run.start) / self.period)
        starts = ()
        if slot < run.position:   # before the start time, or waiting after a skipped cycle
            return self._hold_frame()
        if not run.started or self._pulse >= PULSES_PER_CYCLE:   # a gait-cycle boundary
            if self._gait.active:            # a gait command takes over at the boundary
                self._end_run('replaced by a gait command')
                self._next_cycle()
                return self._plain_frame(self._take_starts())
            if run.max_steps and run.step >= run.max_steps:
                self._finish(run)
                return self._plain_frame(self._take_starts())
            starts = self._begin_cycle(run, slot)
            if self._pulse >= PULSES_PER_CYCLE:   # cycles skipped: stand until the schedule
                self._pending_starts += starts
                if run.max_steps and run.step >= run.max_steps:
                    self._finish(run)
                    return self._plain_frame(self._take_starts())
                return self._hold_frame()
        else:
            self._drop_frames(run, slot)
        run.position += 1
        frame = Frame(self._frames[self._pulse], self._pulse, self._turn, 'run',
                      self._take_starts() + starts)
        self._pulse += 1
        return frame

    def _take_starts(self) -> tuple:
        starts, self._pending_starts = self._pending_starts, ()
        return starts

    def _hold_frame(self):
        """Stand (the rest pose) until the run's next slot; skipped cycles are reported here."""
        return Frame(self.gaits.stand_still, 0, genes.TURN_STAND_STILL, 'waiting',
                     self._take_starts())

    def _finish(self, run):
        self.finished_runs += 1
        self.last_finish = (f'run {run.run} finished: {run.max_steps} gait cycles '
                            f'({run.skipped_total} skipped, {run.dropped_total} pulses dropped '
                            f'to keep the schedule, worst start {run.worst_offset} pulses late)')
        self._run = None
        self._mode = 'idle'
        self._start_cycle(genes.TURN_STAND_STILL, 'idle')

    def _drop_frames(self, run, slot):
        """Behind the schedule: skip repeated frames of this cycle (at most the tolerance)."""
        frames = self._frames
        while slot > run.position and run.dropped < ALIGN_TOLERANCE_PULSES \
                and 2 <= self._pulse < PULSES_PER_CYCLE - 1 \
                and frames[self._pulse] == frames[self._pulse - 1] == frames[self._pulse - 2]:
            self._pulse += 1
            run.position += 1
            run.dropped += 1
            run.dropped_total += 1

    def _begin_cycle(self, run, slot) -> tuple:
        """Start the run's next gait cycle, at most the tolerance late; skip cycles if later."""
        starts = []
        dropped, run.dropped = run.dropped, 0
        lag = slot - run.position
        run.started = True
        while lag > ALIGN_TOLERANCE_PULSES and not (run.max_steps and run.step >= run.max_steps):
            gait = run.controller.next_gait()   # the program keeps the schedule
            starts.append(self._cycle_start(run, gait, lag, dropped, skipped=True))
            run.skipped_total += 1
            run.step += 1
            run.position += PULSES_PER_CYCLE
            lag -= PULSES_PER_CYCLE
            dropped = 0
        if lag < 0 or (run.max_steps and run.step >= run.max_steps):
            self._start_cycle(genes.TURN_STAND_STILL, 'waiting')
            self._pulse = PULSES_PER_CYCLE      # the next frame is a boundary again
            return tuple(starts)
        gait = run.controller.next_gait()
        starts.append(self._cycle_start(run, gait, lag, dropped, skipped=False))
        run.worst_offset = max(run.worst_offset, lag)
        run.step += 1
        self._start_cycle(gait, 'run')
        return tuple(starts)

    def _cycle_start(self, run, gait, lag, dropped, skipped):
        return CycleStart(run.run, run.step, gait, run.controller.cycle,
                          run.start + run.step * PULSES_PER_CYCLE * self.period, max(lag, 0),
                          dropped, skipped, bool(run.max_steps) and run.step == run.max_steps - 1)


class RunStarts:
    """The start time a run was given, ROS ns: its gait cycles' scheduled times are exactly
    start_time + step * 29 * period, so two bridges given one start time report the same."""

    def __init__(self, period: float):
        self.period = float(period)
        self._starts = {}

    def remember(self, run: int, sec: int, nanosec: int):
        """The newest run's start time (a run before it is forgotten)."""
        self._starts = {run: sec * 10 ** 9 + nanosec}

    def scheduled(self, run: int, step: int):
        """(sec, nanosec) when gait cycle `step` of `run` was due, or None (not remembered)."""
        base = self._starts.get(run)
        if base is None:
            return None
        return divmod(base + round(step * PULSES_PER_CYCLE * self.period * 1e9), 10 ** 9)
