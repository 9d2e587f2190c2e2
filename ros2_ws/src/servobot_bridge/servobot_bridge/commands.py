"""What the bridge sends on each pulse: the current command's frames, else stand-still (pure).

Commands:
- a GaitCommand runs gait `turn` for `repetitions` gait cycles (at most 31 x 29 pulses, 22.5 s),
  then stands still; repetitions 0 cancels whatever runs;
- a chromosome runs as the paper's CGA controller (servobot_sim.genes.CycleController): the
  approach cycle, then the push cycle from the gait cycle after the first box contact. It has no
  end, so it is a lease: it stops (stand-still) when no chromosome, team or box_contact message
  has arrived for `command_timeout` seconds. Re-sending the same chromosome renews the lease
  without restarting it.
A new command takes over on the next pulse. Time is passed in (`now`, time.monotonic seconds)
so tests drive it without waiting. Thread-safe: the executor calls the commands, the serial
thread calls next_frame().
"""
from dataclasses import dataclass
import math
import threading

import numpy as np

from servobot_sim import genes

from .frames import PULSES_PER_CYCLE

COMMAND_TIMEOUT_MIN = 0.1
COMMAND_TIMEOUT_MAX = 3600.0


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


@dataclass(frozen=True)
class Frame:
    """One activation to send: servo bits, its pulse within the gait cycle, and the gait index."""
    servos: int
    pulse: int
    gait: int
    source: str = 'idle'   # 'idle', 'gait', 'chromosome' or 'shutdown'


class Commander:
    """Chooses the frame of every pulse."""

    def __init__(self, gait_table, command_timeout: float = 2.0):
        self.gaits = gait_table
        self.command_timeout = check_command_timeout(command_timeout)
        self._lock = threading.Lock()
        self._mode = 'idle'
        self._controller = None
        self._genes = None
        self._lease_end = 0.0
        self._cycles_left = 0
        self._turn = genes.TURN_STAND_STILL
        self._frames = self.gaits.cycle(genes.TURN_STAND_STILL)
        self._pulse = 0
        self._source = 'idle'
        self.last_stop_reason = ''
        self.stops = 0

    # --- commands (executor thread)
    def set_command_timeout(self, value):
        with self._lock:
            self.command_timeout = check_command_timeout(value)

    def run_gait(self, turn, repetitions, now: float):
        """Run gait `turn` for `repetitions` cycles; repetitions 0 cancels. ValueError if bad."""
        turn = genes.check_turn(turn, 'gait_command.turn')
        repetitions = genes.check_repetitions(repetitions, 'gait_command.repetitions')
        with self._lock:
            if repetitions == 0:
                self._stop('cancelled by a gait command with 0 repetitions')
                return
            self._mode, self._controller, self._genes = 'gait', None, None
            self._cycles_left = repetitions
            self._start_cycle(turn, 'gait')

    def run_chromosome(self, chromosome, now: float) -> bool:
        """Run a (2, 9, 2) chromosome as the CGA controller; False if it was already running."""
        chromosome = genes.validate_genes(chromosome, 'chromosome')
        if chromosome.shape != genes.GENOME_SHAPE:
            raise ValueError(f'chromosome must have shape {genes.GENOME_SHAPE}, '
                             f'got {chromosome.shape}')
        with self._lock:
            self._lease_end = now + self.command_timeout
            if self._mode == 'chromosome' and np.array_equal(self._genes, chromosome):
                return False
            self._mode, self._genes = 'chromosome', chromosome.copy()
            self._controller = genes.CycleController(chromosome)
            self._start_cycle(self._controller.next_gait(), 'chromosome')
            return True

    def box_contact(self, contact: bool, now: float):
        """A box_contact message: renews a chromosome's lease; True starts the push cycle."""
        with self._lock:
            if self._mode != 'chromosome':
                return
            self._lease_end = now + self.command_timeout
            if contact:
                self._controller.touch_box()

    def stop(self, reason: str = 'stopped'):
        with self._lock:
            self._stop(reason)

    # --- the serial thread
    def next_frame(self, now: float) -> Frame:
        with self._lock:
            if self._mode == 'chromosome' and now > self._lease_end:
                self._stop(f'command timeout: no chromosome, team or box_contact for '
                           f'{self.command_timeout:g} s')
            if self._pulse >= PULSES_PER_CYCLE:
                self._next_cycle()
            frame = Frame(self._frames[self._pulse], self._pulse, self._turn, self._source)
            self._pulse += 1
            return frame

    def status(self) -> dict:
        with self._lock:
            status = {'mode': self._mode, 'gait': self._turn, 'pulse': self._pulse}
            if self._controller is not None:
                status.update(cycle=genes.CYCLE_NAMES[self._controller.cycle],
                              gene=self._controller.current_gene)
            if self._mode == 'gait':
                status['cycles_left'] = self._cycles_left
            return status

    # --- internals (lock held)
    def _stop(self, reason):
        if self._mode != 'idle':
            self.stops += 1
            self.last_stop_reason = reason
        self._mode, self._controller, self._genes = 'idle', None, None
        self._start_cycle(genes.TURN_STAND_STILL, 'idle')

    def _start_cycle(self, turn, source):
        self._turn = turn
        self._frames = self.gaits.cycle(turn)
        self._pulse = 0
        self._source = source

    def _next_cycle(self):
        if self._mode == 'gait':
            self._cycles_left -= 1
            if self._cycles_left <= 0:
                self._mode = 'idle'
                self._start_cycle(genes.TURN_STAND_STILL, 'idle')
            else:
                self._start_cycle(self._turn, 'gait')
        elif self._mode == 'chromosome':
            self._start_cycle(self._controller.next_gait(), 'chromosome')
        else:
            self._start_cycle(genes.TURN_STAND_STILL, 'idle')
