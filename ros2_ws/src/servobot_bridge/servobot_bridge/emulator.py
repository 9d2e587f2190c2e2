"""A BASIC Stamp II running firmware/servobot_receiver.bs2 behind a USB adapter, on a pty pair.

It runs the firmware's loop with the firmware's timing, from protocol.FIRMWARE_PATHS (the
instruction counts) at Parallax's slow-end instruction time: status (bumper sampled, ACK, READY),
SERIN with a LISTEN_MS timeout that every received byte restarts, the checks, the servo pulse.
What the hardware does and the emulator models:

- no receive buffer: a byte whose start bit comes while the Stamp is not inside SERIN (sending,
  checking, pulsing) is lost; the programming port echoes every byte;
- the line: each byte takes its time on the wire at the PC's baud and stop bits, read from the
  pty's termios as the PC set them; a PC at another baud than the Stamp's garbles every byte;
- the adapter: bytes to the PC wait for the USB adapter's latency timer (`adapter_latency`,
  1 ms = an FTDI chip in low-latency mode, 16 ms = its default);
- DTR: Linux raises DTR at every open of the port, and DTR is wired to the Stamp's reset, so
  every open of the pty by the PC resets the Stamp (RAM cleared, BOOT status) unless
  `dtr_reset=False` (a run cable without DTR); reset() is a reset from anything else;
- a bouncing adapter: bounce() makes the next open fail between pyserial's configuration and its
  flush with termios.error (EIO), as a USB contact bounce does, and the adapter vanishes and
  comes back (in-process only: a pty cannot fail there on its own);
- unplug()/replug(): the pty closes and a new one appears behind the same symlink, as a pulled
  and re-inserted USB cable. The Stamp itself runs on meanwhile (on its battery): its windows
  time out and it stands still on its own after LOST_LIMIT pulses;
- the bumper: `bumper()` is the contact switch, sampled at every status (True = closed);
- the servo config: the pins get servos ^ invert; `on_pulse(pins, t)` is called once per loop as
  the servo pulse starts, with what the pins get (the logical activation when no servo is
  inverted) and the time.

It records every frame it executed with monotonic timestamps (and, optionally, as JSON lines).
For a test that runs it as a process of its own (as a real Stamp is its own machine), `--record
FILE` writes everything it does as JSON lines (the log's events and frames, every pulse with
its pins, the counts whenever they change) and `--control` takes the test's hand on stdin, one
command a line: unplug, replug, reset, bumper closed|open, send HEX, bounce DOWN_S (the
Stamp's side of a bouncing adapter: gone for DOWN_S s). Each command is acknowledged in the
record once done ({"event": "ack", "id": n}, n counting from 1). Times are CLOCK_MONOTONIC,
which every process on the machine shares. No rclpy here.

    stamp_emulator --link /tmp/servobot-stamp     # then: stamp_bridge --port /tmp/servobot-stamp
"""
import argparse
import collections
import ctypes
import ctypes.util
from dataclasses import asdict, dataclass
import errno
import fcntl
import json
import math
import os
import queue
import select
import signal
import struct
import sys
import termios
import threading
import time
import tty

from . import protocol
from .frames import bits_of, load_gait_table
from .link import set_realtime
from .servo_config import ServoConfig, load_servo_config

DTR_PULSE = 0.020        # s DTR stays raised at an open on Linux (pyserial issue #729)
LOW_LATENCY = 0.001      # s: an FTDI adapter in low-latency mode
POLL = 0.005             # s: longest wait before the pty's state is looked at again
GARBLED_TO_STAMP = 0x00  # what a byte at the wrong baud reads as (framing error, not a SYNC)
GARBLED_TO_PC = 0xC3     # ...and on the PC's side (no status byte)
IN_OPEN = 0x20           # inotify: the file was opened (by anyone: every open raises DTR)
SPEEDS = {getattr(termios, f'B{b}'): b for b in (1200, 2400, 4800, 9600, 19200, 38400, 57600,
                                                 115200) if hasattr(termios, f'B{b}')}


@dataclass(frozen=True)
class Executed:
    """A frame the emulated Stamp accepted and pulsed its servos with."""
    index: int
    seq: int
    servos: int
    t_sync: float      # monotonic time its SYNC byte arrived
    t_done: float      # monotonic time its last byte arrived
    pins: int = -1     # what the pins got: servos ^ the servo config's invert mask


class _Event(Exception):  # noqa: N818 - an interrupt of the firmware loop, not an error
    """Unwinds the firmware loop: a reset, an unplug, or stop()."""

    def __init__(self, kind, reason=''):
        super().__init__(kind)
        self.kind = kind
        self.reason = reason


class StampEmulator:
    """The emulated Stamp; start() opens the pty and runs the firmware loop in a thread."""

    def __init__(self, link=None, baud=9600, stand_still=None, listen_ms=protocol.LISTEN_MS,
                 lost_limit=protocol.LOST_LIMIT, pulse_phase=None, log_path=None,
                 realtime_priority=0, clock=time.monotonic, on_pulse=None, bumper=None,
                 instruction_s=protocol.STAMP_INSTRUCTION_S, dtr_reset=True,
                 adapter_latency=LOW_LATENCY, servo_config=None, record_path=None,
                 robot=None):
        self.link = os.path.abspath(link) if link else None
        self.baud = protocol.check_baud(baud)
        # robot: the firmware's robot ('a', 'b'), reported while no frame is held; None: a
        # firmware older than the robot id (it holds NO_SEQ there)
        if robot is not None and robot not in protocol.ROBOT_IDS:
            raise ValueError(f'robot = {robot!r} must be a, b or None')
        self.robot = robot
        self.idle_seq = protocol.NO_SEQ if robot is None else protocol.idle_seq(robot)
        if stand_still is None:
            stand_still = load_gait_table().stand_still
        self.stand_still = stand_still
        self.listen = listen_ms / 1000
        self.lost_limit = lost_limit
        if servo_config is None:
            servo_config = ServoConfig()
        self.servo_config = servo_config
        if not 0.0 <= instruction_s <= 0.01:
            raise ValueError(f'instruction_s = {instruction_s!r} is out of range 0..0.01 s')
        self.instruction_s = instruction_s
        if not 0.0 <= adapter_latency <= 0.255:
            raise ValueError(f'adapter_latency = {adapter_latency!r} is out of range 0..0.255 s '
                             '(an FTDI latency timer is 1..255 ms)')
        self.adapter_latency = adapter_latency
        self.dtr_reset = dtr_reset
        forward = servo_config.forward_pulse_us
        self.times = {path: protocol.stamp_time(path, instruction_s, forward)
                      for path in protocol.FIRMWARE_PATHS}
        # pulse_phase (s): the time from the end of SERIN to the next status, in place of the
        # modelled paths (a test widens the Stamp's deaf time with it)
        self.pulse_phase = pulse_phase
        # the period this Stamp keeps when the PC sends 8N2 at once (for the virtual lab)
        self.pulse_period = protocol.pulse_period(self.baud, protocol.DEFAULT_STOP_BITS, forward)
        self.clock = clock
        # on_pulse(pins, t): once per firmware loop, as its servo pulse starts, with what the
        # pins get (taken this pulse, or held through a missed window) and the time; the
        # virtual lab walks its robot on it. bumper() -> bool: the contact switch, True = closed.
        self.on_pulse = on_pulse
        self.bumper = bumper
        self.realtime_priority = realtime_priority  # like real hardware: its timing is its own
        self.slave_path = None
        self.frames = []
        self.servos = stand_still
        self.pins = servo_config.pins(stand_still)
        self.pc_line = None      # (baud, stop_bits) the PC set on the line, once it opened it
        self.counts = {'pulses': 0, 'timeouts': 0, 'rejected': 0, 'repeats': 0, 'lost_bytes': 0,
                       'boots': 0, 'stand_stills': 0, 'received_bytes': 0, 'dtr_resets': 0,
                       'pc_opens': 0, 'garbled_bytes': 0, 'bounces': 0, 'callback_errors': 0}
        self._master = None
        self._opens = None       # inotify fd watching the pty's opens
        self._pc_open = False
        self._inbox = collections.deque()    # (start, end, byte) on the PC -> Stamp line
        self._outbox = collections.deque()   # (release time, bytes) in the adapter, to the PC
        self._line_free = 0.0                # when the PC -> Stamp line is idle again
        self._pc_byte_time = protocol.byte_time(self.baud, 1)
        self._pc_garbled = False
        self._bouncer = BouncingOpen(lambda: self.slave_path, self._bounced)
        self._bounce_down = 0.05
        self._replug_at = None
        self._requests = queue.Queue()
        self._stop = threading.Event()
        self._changed = threading.Condition()
        self._thread = None
        self._log = open(log_path, 'a', buffering=1) if log_path else None
        # record_path: the log's lines, and every pulse and change of the counts (for a test)
        self._rec = open(record_path, 'a', buffering=1) if record_path else None
        self._rec_lock = threading.Lock()
        self._rec_counts = None
        self._link_lock = claim_link(self.link) if self.link else None

    # --- control (any thread)
    def start(self):
        self._plug()
        self._observe('start', baud=self.baud, stand_still=self.stand_still,
                      pulse_period=self.pulse_period, path=self.slave_path)
        self._thread = threading.Thread(target=self._run, name='stamp_emulator', daemon=True)
        self._thread.start()
        return self

    def stop(self):
        self._stop.set()
        if self._thread is not None:
            self._thread.join(2.0)
            self._thread = None
        self._unplug()
        self._bouncer.disarm()
        self._observe_counts()
        self._observe('stopped', frames=len(self.frames))
        with self._rec_lock:
            for stream in (self._log, self._rec):
                if stream is not None:
                    stream.close()
            self._log = self._rec = None
        if self._link_lock is not None:
            os.close(self._link_lock)   # the lock goes with it; the file stays (see claim_link)
            self._link_lock = None

    def unplug(self):
        """Pull the cable: the pty closes (the bridge sees EIO) and the link path vanishes."""
        self._request('unplug')

    def replug(self):
        """Push it back in: a new pty behind the same link path (the PC's open resets it)."""
        self._request('replug')

    def reset(self):
        """Reset the Stamp now (a DTR glitch, a brown-out, its reset button): RAM cleared."""
        self._request('reset')

    def bounce(self, times=1, down=0.05):
        """The next `times` opens of the port bounce: termios.error, the adapter gone for `down` s.

        Patches termios.tcflush in this process while bounces remain: the PC must run in-process.
        """
        if times < 1 or not 0 < down <= 5:
            raise ValueError('bounce needs times >= 1 and 0 < down <= 5 s')
        self._bounce_down = down
        self._bouncer.arm(times)

    def send_to_pc(self, data: bytes):
        """Put raw bytes on the Stamp-to-PC line (noise, for tests)."""
        self._request(('send', bytes(data)))

    @property
    def plugged(self):
        return self._master is not None

    def wait_frames(self, count, timeout) -> bool:
        """Wait until `count` frames have been executed in all; False on timeout."""
        end = time.monotonic() + timeout
        with self._changed:
            while len(self.frames) < count:
                remaining = end - time.monotonic()
                if remaining <= 0:
                    return False
                self._changed.wait(remaining)
        return True

    def _request(self, what):
        done = threading.Event()
        if self._thread is None or not self._thread.is_alive():
            self._handle(what)
            return
        self._requests.put((what, done))
        done.wait(2.0)

    def _handle(self, what):
        if what == 'unplug':
            self._unplug()
            self._record('unplug')
        elif what == 'replug':
            if not self.plugged:
                self._plug()
        elif what == 'reset':
            if self._thread is not None and self._thread.is_alive():
                raise _Event('reset', 'reset()')   # unwinds the firmware loop: RAM cleared
        elif what == 'bounce':
            self._unplug()
            self._record('bounce', down=self._bounce_down)
            self._replug_at = self.clock() + self._bounce_down
        elif what[0] == 'send' and self.plugged:
            self._emit(what[1], self.clock())

    # --- the adapter's bounce
    def _bounced(self):
        """An open of the port bounced (BouncingOpen): the adapter is gone for a while."""
        self.counts['bounces'] += 1
        self._requests.put(('bounce', threading.Event()))

    # --- the pty
    def _plug(self):
        master, slave = os.openpty()
        tty.setraw(slave)   # no line discipline between the bridge and the "Stamp"
        self.slave_path = os.ttyname(slave)
        os.close(slave)     # the PC's opens then show as the master's hang-up clearing
        os.set_blocking(master, False)
        self._master = master
        self._opens = _watch_opens(self.slave_path)
        self._poller = select.poll()
        self._poller.register(master, select.POLLIN)
        self._pc_open = False
        self._replug_at = None
        if self.link:
            tmp = f'{self.link}.{os.getpid()}.tmp'
            if os.path.lexists(tmp):
                os.unlink(tmp)
            os.symlink(self.slave_path, tmp)
            os.replace(tmp, self.link)
        self._record('plug', path=self.slave_path)

    def _unplug(self):
        if self._master is None:
            return
        if self.link and os.path.islink(self.link) \
                and os.readlink(self.link) == self.slave_path:
            os.unlink(self.link)
        for fd in (self._master, self._opens):
            try:
                if fd is not None:
                    os.close(fd)
            except OSError:
                pass
        self._master = self._opens = None
        self._opens = None       # inotify fd watching the pty's opens
        self._pc_open = False
        self._inbox.clear()
        self._outbox.clear()

    def _pc_connected(self) -> bool:
        if self._master is None:
            return False
        return not any(ev & select.POLLHUP for _, ev in self._poller.poll(0))

    def _line_settings(self):
        """The baud and stop bits the PC set on the port, from the pty's termios."""
        try:
            attrs = termios.tcgetattr(self._master)
        except termios.error:
            return
        baud = SPEEDS.get(attrs[5], 0)
        stop_bits = 2 if attrs[2] & termios.CSTOPB else 1
        if self.pc_line != (baud, stop_bits):
            self._observe('pc_line', baud=baud, stop_bits=stop_bits)
        self.pc_line = (baud, stop_bits)
        self._pc_garbled = baud != self.baud
        self._pc_byte_time = protocol.byte_time(baud or self.baud, stop_bits)

    # --- the line, both ways (emulator thread)
    def _emit(self, data, t):
        """Bytes leaving the Stamp at `t`: through the adapter, to the PC."""
        if self.adapter_latency > 0:   # the latency timer ticks freely
            t = math.ceil(t / self.adapter_latency) * self.adapter_latency
        self._outbox.append((t, bytes(data)))

    def _flush_outbox(self, now):
        while self._outbox and self._outbox[0][0] <= now:
            _, data = self._outbox.popleft()
            if not self._pc_open:
                continue   # nobody has the port open: the bytes are gone, as on a real wire
            if self._pc_garbled:
                data = bytes((GARBLED_TO_PC,)) * len(data)
            try:
                os.write(self._master, data)
            except OSError:
                pass

    def _take_input(self, now):
        try:
            data = os.read(self._master, 256)
        except (BlockingIOError, InterruptedError):
            return
        except OSError:   # EIO: the PC closed the port
            return
        self.counts['received_bytes'] += len(data)
        self._line_settings()   # as the PC set them by now
        if self._pc_garbled:
            self.counts['garbled_bytes'] += len(data)
            data = bytes((GARBLED_TO_STAMP,)) * len(data)
        for byte in data:
            start = max(self._line_free, now)
            end = start + self._pc_byte_time
            self._line_free = end
            self._inbox.append((start, end, byte))

    def _watch_port(self, now):
        """Follow the PC's opens and closes of the port; an open raises DTR: a reset.

        Every open counts, however short (a second bridge's open that then fails its lock):
        the kernel raises DTR at open(2). Opens come from inotify where there is one, else from
        the master's hang-up clearing.
        """
        connected = self._pc_connected()
        opened = _open_events(self._opens)
        if opened is None:
            opened = int(connected and not self._pc_open)
        if connected != self._pc_open:
            self._pc_open = connected
            self._record('pc_open' if connected else 'pc_close')
        if opened:
            self.counts['pc_opens'] += opened
            self._outbox.clear()
            self._inbox.clear()
            if self.dtr_reset:
                self.counts['dtr_resets'] += 1
                raise _Event('reset', 'DTR raised by an open of the port')

    def _advance(self, until, serin=None):
        """Let the line run until `until`, the Stamp busy, or (serin) inside SERIN.

        serin = [receiver, listening_since, timeout_end, t_sync]: bytes whose start bit comes
        while listening are fed to the receiver, and each one restarts the timeout; returns
        (Received, t_sync, t_done) once a frame is complete, else None at `until`. Without
        serin every arriving byte is lost. Raises _Event on reset, unplug or stop.
        """
        while True:
            if self._stop.is_set():
                raise _Event('stop')
            self._service()
            now = self.clock()
            if self._master is None:
                if self._replug_at is not None and now >= self._replug_at:
                    self._plug()
                    continue
                if now >= until:
                    return None
                time.sleep(min(until - now, POLL))
                continue
            self._watch_port(now)
            self._flush_outbox(now)
            while self._inbox and self._inbox[0][1] <= now:
                start, end, byte = self._inbox.popleft()
                self._emit(bytes((byte,)), end)   # the programming port echoes it
                if serin is None or start < serin[1]:
                    self.counts['lost_bytes'] += 1
                    continue
                serin[2] = end + self.listen       # every byte restarts SERIN's timeout
                result = serin[0].feed(byte)
                if byte == protocol.SYNC and serin[0].in_frame and serin[3] is None:
                    serin[3] = end
                if result is not None:
                    return result, serin[3], end
            if serin is not None:
                until = serin[2]
            if now >= until:
                return None
            wake = min(until, now + POLL)
            if self._inbox:
                wake = min(wake, self._inbox[0][1])
            if self._outbox:
                wake = min(wake, self._outbox[0][0])
            timeout = max(0.0, wake - now)
            if self._pc_open:
                select.select([self._master], [], [], timeout)
                self._take_input(self.clock())
            else:
                time.sleep(timeout)

    def _busy(self, duration):
        """Not in SERIN for `duration`: whatever arrives is echoed and lost."""
        self._advance(self.clock() + duration)

    def _serout(self, byte):
        start = self.clock()
        self._busy(protocol.byte_time(self.baud, 1))   # the Stamp's SEROUT: one stop bit
        self._emit(bytes((byte,)), max(self.clock(), start))

    def _serin(self):
        """SERIN 16, baud, LISTEN_MS, Missed, [WAIT(SYNC), seqIn, highIn, lowIn, checkIn]."""
        now = self.clock()
        return self._advance(now + self.listen,
                             [protocol.FrameReceiver(), now, now + self.listen, None])

    # --- the firmware (emulator thread)
    def _run(self):
        if self.realtime_priority:
            error = set_realtime(self.realtime_priority)
            self._observe('realtime', priority=self.realtime_priority, error=error)
        reason = 'power-up'
        while not self._stop.is_set():
            try:
                self._firmware(reason)
            except _Event as event:
                if event.kind == 'stop':
                    return
                reason = event.reason
                self._record('reset', reason=reason)
                try:   # held in reset while DTR is high: deaf and mute
                    self._advance(self.clock() + (DTR_PULSE if 'DTR' in reason else 0.001))
                except _Event as again:
                    if again.kind == 'stop':
                        return

    def _firmware(self, reason):
        """Init, then Main forever (until an _Event)."""
        self.counts['boots'] += 1
        self.servos, self.pins = self.stand_still, self.servo_config.pins(self.stand_still)
        last_seq, flags, lost = self.idle_seq, protocol.READY_BOOT, 0
        self._busy(self.times['init'])
        while True:
            # Main: sample the bumper, send the status
            if self._bumper_closed():
                flags |= protocol.READY_BUMPER
                self._busy(self.times['bumper_closed'])
            self._busy(self.times['status'])
            self._serout(protocol.status_ack(last_seq))
            self._serout(protocol.ready_byte(flags))
            flags = 0
            self._busy(self.times['listen'])
            received = self._serin()
            while received is not None and not received[0].error \
                    and received[0].seq == last_seq:
                # a resend of the activation it holds: not run again, and it does not use up
                # the window, which the PC's next frame may still need
                self.counts['repeats'] += 1
                self._busy(self.times['resend'])
                received = self._serin()
            modelled = self.pulse_phase is None
            if received is None:
                flags = protocol.READY_MISSED
                lost += 1
                self.counts['timeouts'] += 1
                self._busy(self.times['missed'] if modelled else 0.0)
            elif received[0].error:
                flags = protocol.READY_MISSED | protocol.READY_REJECTED
                lost += 1
                self.counts['rejected'] += 1
                self._record('rejected', reason=received[0].error)
                self._busy(self.times['rejected'] if modelled else 0.0)
            else:
                frame, t_sync, t_done = received
                lost = 0
                last_seq, self.servos = frame.seq, frame.servos
                self.pins = self.servo_config.pins(frame.servos)
                with self._changed:
                    executed = Executed(len(self.frames), frame.seq, frame.servos, t_sync,
                                        t_done, self.pins)
                    self.frames.append(executed)
                    self._changed.notify_all()
                if self._log is not None or self._rec is not None:
                    self._record('frame', **asdict(executed), bits=bits_of(frame.servos))
                self._busy(self.times['accept'] if modelled else 0.0)
            lost = min(lost, self.lost_limit)
            if lost >= self.lost_limit:
                last_seq = self.idle_seq          # whatever comes next is a new activation
                self._busy(self.times['stand_still'])
                if self.servos != self.stand_still:
                    self.servos = self.stand_still   # the Stamp's own watchdog
                    self.pins = self.servo_config.pins(self.stand_still)
                    self.counts['stand_stills'] += 1
                    self._record('stand_still', after_lost=lost)
            # Pulse: all twelve servo pulses start together
            self.counts['pulses'] += 1
            if self._rec is not None:
                self._observe('pulse', pins=self.pins, servos=self.servos)
                self._observe_counts()
            if self.on_pulse is not None:
                self._call(self.on_pulse, self.pins, self.clock())
            self._busy(self.times['pulse'] if modelled else self.pulse_phase)

    def _bumper_closed(self) -> bool:
        return bool(self.bumper is not None and self._call(self.bumper))

    def _call(self, function, *args):
        try:
            return function(*args)
        except Exception as exc:  # noqa: BLE001 - a hook's bug must not stop the Stamp
            self.counts['callback_errors'] += 1
            if self.counts['callback_errors'] == 1:
                print(f'stamp_emulator: callback {function!r} failed: {exc!r}', file=sys.stderr)
            return None

    def _service(self):
        while True:
            try:
                what, done = self._requests.get_nowait()
            except queue.Empty:
                return
            try:
                self._handle(what)
            finally:
                done.set()

    def _record(self, event, **fields):
        if self._log is None and self._rec is None:
            return
        if self._rec is not None:
            self._observe_counts()   # the counts as of this event come before it
        line = json.dumps({'t': round(self.clock(), 6), 'event': event, **fields}) + '\n'
        with self._rec_lock:
            for stream in (self._log, self._rec):
                if stream is not None:
                    stream.write(line)

    def _observe(self, event, **fields):
        """A line for the record only (pulses, counts, acks): the log stays as it was."""
        if self._rec is None:
            return
        line = json.dumps({'t': self.clock(), 'event': event, **fields}) + '\n'
        with self._rec_lock:
            if self._rec is not None:
                self._rec.write(line)

    def _observe_counts(self):
        counts = dict(self.counts)
        if counts != self._rec_counts:
            self._rec_counts = counts
            self._observe('counts', counts=counts)

    # --- a test's hand (--control): one command a line
    def control(self, line, switch=None):
        """Do one control command (module docstring); raises ValueError for a bad one."""
        words = line.split()
        command, args = (words[0], words[1:]) if words else ('', [])
        if command in ('unplug', 'replug', 'reset') and not args:
            getattr(self, command)()
        elif command == 'bumper' and args in (['closed'], ['open']) and switch is not None:
            switch[0] = args[0] == 'closed'
        elif command == 'send' and len(args) == 1:
            self.send_to_pc(bytes.fromhex(args[0]))
        elif command == 'bounce' and len(args) == 1 and 0 < float(args[0]) <= 5:
            self.counts['bounces'] += 1
            self._bounce_down = float(args[0])
            self._request('bounce')
        else:
            raise ValueError(f'unknown control command {line.strip()!r}')


class BouncingOpen:
    """The PC's side of a USB contact that bounces: the next opens of the pty that path() names
    fail between pyserial's configuration and its flush with termios.error (EIO), as an
    adapter's bounce makes them; on_bounce() is called at each (the adapter vanishes). It
    patches termios.tcflush in this process while bounces remain, so the PC must run here."""

    def __init__(self, path, on_bounce):
        self.path, self.on_bounce = path, on_bounce
        self.left = 0
        self._real = None

    def arm(self, times):
        self.left += times
        if self._real is None:
            self._real = termios.tcflush
            termios.tcflush = self._tcflush

    def disarm(self):
        if self._real is not None:
            termios.tcflush = self._real
            self._real = None

    def _tcflush(self, fd, queue_selector):
        real = self._real or termios.tcflush
        try:
            ours = self.path() is not None and os.ttyname(fd) == self.path()
        except OSError:
            ours = False
        if ours and self.left > 0:
            self.left -= 1
            if self.left == 0:
                self.disarm()
            self.on_bounce()
            raise termios.error(errno.EIO, 'Input/output error')
        return real(fd, queue_selector)


_libc = None


def _watch_opens(path):
    """An inotify fd reporting every open of `path`, or None where there is no inotify."""
    global _libc
    try:
        if _libc is None:
            _libc = ctypes.CDLL(ctypes.util.find_library('c'), use_errno=True)
        fd = _libc.inotify_init1(os.O_NONBLOCK | os.O_CLOEXEC)
        if fd < 0:
            return None
        if _libc.inotify_add_watch(fd, path.encode(), IN_OPEN) < 0:
            os.close(fd)
            return None
        return fd
    except (OSError, AttributeError):
        return None


def _open_events(fd):
    """Opens reported since the last call (identical unread events coalesce), None: no inotify."""
    if fd is None:
        return None
    try:
        data = os.read(fd, 4096)
    except BlockingIOError:
        return 0
    except OSError:
        return None
    count = 0
    while len(data) >= 16:
        _, mask, _, length = struct.unpack_from('iIII', data)
        count += bool(mask & IN_OPEN)
        data = data[16 + length:]
    return count


def claim_link(link):
    """Hold LINK.lock (flock) for the emulator's life: a second emulator (a second virtual_lab)
    never repoints, nor at its end deletes, a link another one holds. The holder's pid is in
    the file. The file is never deleted: deleting it would let two holders lock two files.
    Returns the fd; ValueError naming the holder if it is held."""
    path = f'{link}.lock'
    fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        holder = os.pread(fd, 32, 0).decode(errors='replace').strip() or 'unknown'
        os.close(fd)
        raise ValueError(f'{link} is held by another Stamp emulator (pid {holder}, lock '
                         f'{path}): a second virtual_lab or stamp_emulator on the same links? '
                         'Not repointing it; stop that one or give another link path') from None
    except BaseException:
        os.close(fd)
        raise
    os.ftruncate(fd, 0)
    os.pwrite(fd, f'{os.getpid()}\n'.encode(), 0)
    return fd


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog='stamp_emulator',
        description="Emulate the ServoBot's BASIC Stamp II (firmware/servobot_receiver.bs2) "
                    'behind a USB adapter on a pty pair, for stamp_bridge dry runs without '
                    'hardware. Prints the pty path; with --link it also keeps a symlink to it.')
    parser.add_argument('--link', help='keep a symlink at this path pointing to the pty '
                        '(give it to stamp_bridge --port)')
    parser.add_argument('--baud', type=int, default=9600,
                        help="the Stamp's baud rate: 4800 or 9600 (default 9600)")
    parser.add_argument('--log', help='append every executed frame and event as JSON lines')
    parser.add_argument('--frames', type=int, default=0,
                        help='exit after executing this many frames (default: run until Ctrl-C)')
    parser.add_argument('--adapter-latency-ms', type=float, default=LOW_LATENCY * 1000,
                        metavar='MS', help='USB adapter latency timer, 0..255 ms (default 1: an '
                        'FTDI in low-latency mode; 16 is its default; 0: none)')
    parser.add_argument('--no-dtr-reset', action='store_true',
                        help='the run cable has no DTR: opening the port does not reset the Stamp')
    parser.add_argument('--servo-config', metavar='FILE',
                        help='servo config YAML of the robot (invert mask, pulse widths)')
    parser.add_argument('--robot', choices=sorted(protocol.ROBOT_IDS),
                        help="the firmware's robot, reported in its statuses while it holds "
                             'no frame (default: none, as firmware older than the robot id)')
    parser.add_argument('--record', metavar='FILE',
                        help='write every event, frame, pulse and change of the counts as JSON '
                             'lines (for a test that runs the Stamp as its own process)')
    parser.add_argument('--control', action='store_true',
                        help='take commands on stdin, one a line (unplug, replug, reset, '
                             'bumper closed|open, send HEX, bounce DOWN_S), acknowledged in '
                             'the --record file; exit at the end of stdin')
    parser.add_argument('--listen-ms', type=int, default=protocol.LISTEN_MS, metavar='MS',
                        help=f'SERIN timeout, 1..1000 ms (default {protocol.LISTEN_MS}, the '
                             "firmware's)")
    parser.add_argument('--pulse-phase', type=float, default=None, metavar='S',
                        help='s from the end of SERIN to the next status, in place of the '
                             "firmware's paths (a test widens the deaf time with it)")
    parser.add_argument('--realtime-priority', type=int, default=0, metavar='P',
                        help='run the emulated Stamp under SCHED_FIFO priority P (1..99) if '
                             "allowed, so its timing is not the host's load (default 0: off)")
    args = parser.parse_args(argv)
    try:
        protocol.check_baud(args.baud, '--baud')
        if args.frames < 0:
            raise ValueError(f'--frames = {args.frames} must be 0 or more')
        if not 0 <= args.realtime_priority <= 99:
            raise ValueError(f'--realtime-priority = {args.realtime_priority} is out of range '
                             '0..99')
        if not 1 <= args.listen_ms <= 1000:
            raise ValueError(f'--listen-ms = {args.listen_ms} is out of range 1..1000')
        if args.pulse_phase is not None and not 0 <= args.pulse_phase <= 5:
            raise ValueError(f'--pulse-phase = {args.pulse_phase:g} is out of range 0..5 s')
        if args.control and not args.record:
            raise ValueError('--control needs --record (where its commands are acknowledged)')
        if not 0 <= args.adapter_latency_ms <= 255:
            raise ValueError(f'--adapter-latency-ms = {args.adapter_latency_ms:g} is out of '
                             'range 0..255')
        servo = None
        if args.servo_config:
            servo = load_servo_config(args.servo_config)
        switch = [False]   # the bumper's contact switch (--control: bumper closed|open)
        emulator = StampEmulator(link=args.link, baud=args.baud, log_path=args.log,
                                 realtime_priority=args.realtime_priority,
                                 adapter_latency=args.adapter_latency_ms / 1000,
                                 dtr_reset=not args.no_dtr_reset, servo_config=servo,
                                 record_path=args.record, listen_ms=args.listen_ms,
                                 pulse_phase=args.pulse_phase, robot=args.robot,
                                 bumper=(lambda: switch[0]) if args.control else None)
        emulator.start()
    except (ValueError, OSError) as exc:
        print(f'stamp_emulator: {exc}', file=sys.stderr)
        return 2
    stop = threading.Event()
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: stop.set())
    if args.control:
        threading.Thread(target=_take_control, args=(emulator, switch, stop), daemon=True,
                         name='stamp_control').start()
    port = args.link or emulator.slave_path
    print(f'stamp_emulator: Stamp on {emulator.slave_path}'
          + (f' (link {args.link})' if args.link else '')
          + f'; run: ./run servobot_bridge stamp_bridge --port {port}', flush=True)
    try:
        while not stop.is_set():
            if args.frames and len(emulator.frames) >= args.frames:
                break
            stop.wait(0.1)
    finally:
        emulator.stop()
    counts = ' '.join(f'{k}={v}' for k, v in emulator.counts.items())
    print(f'stamp_emulator: executed {len(emulator.frames)} frames; {counts}', flush=True)
    return 0


def _take_control(emulator, switch, stop):
    """--control: each line of stdin is a command; acknowledged in the record once done."""
    for n, line in enumerate(sys.stdin, start=1):
        try:
            emulator.control(line, switch)
            emulator._observe('ack', id=n, command=line.strip())
        except ValueError as exc:
            emulator._observe('ack', id=n, command=line.strip(), error=str(exc))
    stop.set()   # the controller is gone: so is its Stamp


if __name__ == '__main__':
    sys.exit(main())
