"""An emulated BASIC Stamp in a process of its own, for a test's link or bridge to drive.

A real Stamp is its own machine: nothing the PC does slows it down. So each Stamp a test
drives is a `stamp_emulator` process (servobot_bridge.emulator) on a pty, and a busy test
process (the GIL, a loaded host) cannot starve it. The test reads what the Stamp did from the
emulator's record, a JSON-lines file it appends to as it goes (--record): every executed frame
with its times (Executed), every pulse with its pins, its counts, the PC's line settings. The
test's hand (unplug, replug, reset, the bumper, noise on the line, a bouncing adapter) goes to
the process on its stdin (--control); each command returns once the Stamp acknowledged it.
Times are CLOCK_MONOTONIC, the same clock as the test's time.monotonic().

A process of its own escapes this process's GIL, not the host's CPUs: on a loaded 2-core host a
plain process still wakes late (its listen window then opens late, and the PC's frame, on time,
is lost), as no real Stamp does. So it runs its firmware thread under SCHED_FIFO
(--realtime-priority REALTIME_PRIORITY, as the bridge benchmark runs its emulator) where the
host allows it; `realtime` says whether it got it. The emulator only sleeps and waits on the
pty, so a real-time priority costs the host nothing but prompt wake-ups.

    def test_something(stamp):            # fixture: a factory; every Stamp stopped at the end
        emu = stamp(baud=4800)
        link = StampLink(emu.link, 4800, ...)
        assert emu.wait_frames(40, 10.0)
        emu.frames[-1].servos, emu.counts['timeouts'], emu.pulses[-1].pins

`module_stamp` is the same for a module's shared rig. The Stamps inside the virtual lab
(servobot_lab) are part of its world and stay threads of the lab.
"""
import collections
import json
import os
import pathlib
import subprocess
import sys
import threading
import time

import pytest
import yaml

from servobot_bridge.emulator import BouncingOpen, Executed

from .processes import stop_process
from .waiting import wait_until

STARTUP = 60.0   # s a Python process may take to start on a loaded 2-core machine
REALTIME_PRIORITY = 20   # SCHED_FIFO priority of the emulated Stamp (servobot_bridge.bench's)
ACK_TIMEOUT = 10.0
Pulse = collections.namedtuple('Pulse', 't pins servos')   # one servo pulse of the Stamp
_EXECUTED = tuple(Executed.__dataclass_fields__)


class Stamp:
    """One stamp_emulator process; `link` is the symlink to its pty (give it to the PC)."""

    def __init__(self, folder, name='stamp', baud=9600, listen_ms=None, pulse_phase=None,
                 adapter_latency=None, dtr_reset=True, servo_config=None, robot=None):
        """adapter_latency: s (None: the emulator's 1 ms); servo_config: a dict as a robot's
        servo config YAML holds it (None: the shipped default); robot: the firmware's robot
        id, 'a' or 'b' (None: firmware older than the id)."""
        self.folder = pathlib.Path(folder)
        self.folder.mkdir(parents=True, exist_ok=True)
        self.name = name
        self.link = str(self.folder / name)
        self.record_path = self.folder / f'{name}.jsonl'
        self.log_path = self.folder / f'{name}.log'
        self.command = [sys.executable, '-m', 'servobot_bridge.emulator', '--link', self.link,
                        '--record', str(self.record_path), '--control', '--baud', str(baud),
                        '--realtime-priority', str(REALTIME_PRIORITY)]
        if listen_ms is not None:
            self.command += ['--listen-ms', str(listen_ms)]
        if pulse_phase is not None:
            self.command += ['--pulse-phase', repr(pulse_phase)]
        if adapter_latency is not None:
            self.command += ['--adapter-latency-ms', repr(adapter_latency * 1000)]
        if not dtr_reset:
            self.command += ['--no-dtr-reset']
        if robot is not None:
            self.command += ['--robot', robot]
        if servo_config is not None:
            path = self.folder / f'{name}_servos.yaml'
            path.write_text(yaml.safe_dump(servo_config))
            self.command += ['--servo-config', str(path)]
        self.proc = None
        self._lock = threading.Lock()
        self._offset = 0
        self._partial = b''
        self._frames, self._pulses, self._events = [], [], []
        self._counts = {}
        self._acks = {}
        self._sent = 0
        self._stdin_lock = threading.Lock()   # the test's thread and the PC's link thread
        self._start = None
        self.pc_line = None
        self._bouncer = BouncingOpen(lambda: os.path.realpath(self.link), self._bounced)
        self._bounce_down = 0.05

    # --- the process
    def start(self):
        self.record_path.write_text('')
        self._log = open(self.log_path, 'w')
        self.proc = subprocess.Popen(self.command, stdin=subprocess.PIPE, stdout=self._log,
                                     stderr=subprocess.STDOUT, text=True,
                                     env=dict(os.environ, PYTHONUNBUFFERED='1'))
        wait_until(lambda: self._started() or self.proc.poll() is not None, STARTUP,
                   f'the emulated Stamp {self.name} to start')
        assert self._started(), f'stamp_emulator exited {self.proc.returncode}: {self.log()}'
        return self

    def _started(self):
        self._read()
        return self._start is not None and os.path.islink(self.link)

    def log(self):
        return self.log_path.read_text() if self.log_path.exists() else ''

    def stop(self):
        """Ctrl-C to the process (it writes its last counts), then the record's last lines."""
        self._bouncer.disarm()
        if self.proc is None:
            return
        stop_process(self.proc)
        try:
            self.proc.stdin.close()
        except OSError:
            pass
        self._log.close()
        self._read()
        self.proc = None

    # --- what it did (read from the record as it grows)
    def _read(self):
        with self._lock:
            try:
                with open(self.record_path, 'rb') as stream:
                    stream.seek(self._offset)
                    data = stream.read()
            except FileNotFoundError:
                return
            self._offset += len(data)
            data = self._partial + data
            lines = data.split(b'\n')
            self._partial = lines.pop()   # a line still being written
            for line in lines:
                if line:
                    self._take(json.loads(line))

    def _take(self, rec):
        event = rec['event']
        if event == 'pulse':
            self._pulses.append(Pulse(rec['t'], rec['pins'], rec['servos']))
        elif event == 'frame':
            self._frames.append(Executed(**{k: rec[k] for k in _EXECUTED}))
        elif event == 'counts':
            self._counts = rec['counts']
        elif event == 'ack':
            self._acks[rec['id']] = rec
        elif event == 'pc_line':
            self.pc_line = (rec['baud'], rec['stop_bits'])
        else:
            if event == 'start':
                self._start = rec
            self._events.append(rec)

    @property
    def frames(self):
        """Every frame the Stamp executed so far, in order (emulator.Executed)."""
        self._read()
        return self._frames

    @property
    def pulses(self):
        """Every servo pulse so far (Pulse: monotonic time, pins, logical servos)."""
        self._read()
        return self._pulses

    @property
    def counts(self):
        """The emulator's counts (pulses, timeouts, rejected, repeats, lost_bytes, boots, ...)
        as of its last pulse."""
        self._read()
        return dict(self._counts)

    def events(self, kind=None):
        """The record's other events (start, plug, unplug, reset, pc_open, stand_still, ...)."""
        self._read()
        return [e for e in self._events if kind is None or e['event'] == kind]

    @property
    def servos(self):
        """The activation the Stamp holds (that of its last pulse)."""
        pulses = self.pulses
        return pulses[-1].servos if pulses else self.stand_still

    @property
    def stand_still(self):
        return self._start['stand_still']

    @property
    def pulse_period(self):
        """The period this Stamp keeps when the PC sends 8N2 at once (emulator.pulse_period)."""
        return self._start['pulse_period']

    @property
    def realtime(self):
        """Whether its firmware thread runs under SCHED_FIFO (None: not known yet)."""
        granted = self.events('realtime')
        return None if not granted else not granted[-1]['error']

    @property
    def plugged(self):
        """Whether the cable is in (the last of its plug, unplug and bounce events)."""
        last = [e for e in self.events() if e['event'] in ('plug', 'unplug', 'bounce')]
        return bool(last) and last[-1]['event'] == 'plug'

    @property
    def slave_path(self):
        """The pty the link points to now (a replug makes a new one)."""
        plugs = self.events('plug')
        return plugs[-1]['path']

    def wait_frames(self, count, timeout):
        """True once `count` frames have been executed in all; False at the deadline."""
        deadline = time.monotonic() + timeout
        while len(self.frames) < count:
            if time.monotonic() >= deadline or (self.proc is not None
                                                and self.proc.poll() is not None):
                return len(self.frames) >= count
            time.sleep(0.005)
        return True

    def wait(self, predicate, timeout, what):
        """wait_until(predicate, ...), failing at once if the Stamp's process has died."""
        def check():
            if self.proc is not None and self.proc.poll() is not None:
                raise AssertionError(f'stamp_emulator {self.name} exited while waiting for '
                                     f'{what}: {self.log()}')
            return predicate()
        return wait_until(check, timeout, what)

    def wait_pulses(self, count, timeout=5.0):
        """Until the Stamp has pulsed `count` more times (its own clock); its pulse count."""
        target = self.counts.get('pulses', 0) + count
        self.wait(lambda: self.counts.get('pulses', 0) >= target, timeout,
                  f'{count} pulses of the Stamp')
        return target

    # --- the test's hand
    def _write(self, line):
        with self._stdin_lock:
            self._sent += 1
            self.proc.stdin.write(line + '\n')
            self.proc.stdin.flush()
            return self._sent

    def _control(self, line):
        n = self._write(line)
        ack = self.wait(lambda: self._read() or self._acks.get(n), ACK_TIMEOUT,
                        f'the Stamp to do {line!r}')
        assert 'error' not in ack, ack['error']

    def unplug(self):
        """Pull the cable: the pty closes (the PC sees EIO) and the link path vanishes."""
        self._control('unplug')

    def replug(self):
        """Push it back in: a new pty behind the same link path (the PC's open resets it)."""
        self._control('replug')

    def reset(self):
        """Reset the Stamp now (brown-out, reset button): RAM cleared."""
        self._control('reset')

    def set_bumper(self, closed):
        """The bumper's contact switch, sampled at every status."""
        self._control('bumper ' + ('closed' if closed else 'open'))

    def send_to_pc(self, data):
        """Raw bytes on the Stamp-to-PC line (noise)."""
        self._control('send ' + bytes(data).hex())

    def bounce(self, times=1, down=0.05):
        """The PC's next `times` opens of the port bounce, as a USB contact does: the open
        fails with termios.error (EIO) and the adapter is gone for `down` s. The failing open
        is the PC's, so it is made here, in the PC's process (emulator.BouncingOpen); the
        Stamp's process unplugs and replugs (its `bounce` command)."""
        if times < 1 or not 0 < down <= 5:
            raise ValueError('bounce needs times >= 1 and 0 < down <= 5 s')
        self._bounce_down = down
        self._bouncer.arm(times)

    def _bounced(self):   # not waited for: the open fails now, as the contact bounces
        self._write(f'bounce {self._bounce_down!r}')


class _Stamps:
    def __init__(self, folder):
        self.folder = folder
        self.started = []

    def __call__(self, name='stamp', **options):
        stamp = Stamp(self.folder, name, **options).start()
        self.started.append(stamp)
        return stamp

    def stop_all(self):
        for stamp in reversed(self.started):
            stamp.stop()


@pytest.fixture()
def stamp(tmp_path):
    """A factory of emulated Stamps, each in its own process: stamp(name='stamp', baud=9600,
    listen_ms=None, pulse_phase=None, adapter_latency=None, dtr_reset=True,
    servo_config=None, robot=None) -> Stamp. All stopped at the end of the test."""
    stamps = _Stamps(tmp_path / 'stamps')
    yield stamps
    stamps.stop_all()


@pytest.fixture(scope='module')
def module_stamp(tmp_path_factory):
    """stamp, for a module's shared rig: stopped at the end of the module."""
    stamps = _Stamps(tmp_path_factory.mktemp('stamps'))
    yield stamps
    stamps.stop_all()
