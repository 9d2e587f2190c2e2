"""The PC end of the Stamp link: serial I/O in its own thread, the 25 ms frame clock, faults.

No rclpy here: the node passes callbacks. Per pulse the thread waits for the Stamp's status
(ACK last_seq + READY), sleeps to the pulse's absolute deadline (time.monotonic, so no drift
accumulates) and sends one frame. The next status says whether the Stamp executed it (ACK = its
seq); if not, the same frame goes again with the same seq, which the Stamp never runs twice. The
port is opened exclusively with DTR and RTS held low (DTR resets the Stamp); on any serial error
the port is closed and reopened with exponential backoff, and the clock and the frame source
resume where they were.
"""
import collections
import os
import select
import sys
import threading
import time

import serial

from . import protocol
from .commands import Frame

READY_TIMEOUT = 0.25   # s without a READY before the link counts as 'stamp_silent'
READY_MARGIN = 0.008   # s: a READY older than LISTEN_MS minus this is not answered
POLL = 0.01            # s: longest blocking read, so stop() is seen promptly
SPIN = 0.001           # s before a deadline spent polling the clock instead of sleeping
LATE = 0.002           # s after its deadline a frame counts as late


class StampLink:
    """Keeps frames flowing to a BASIC Stamp on `port` until stop()."""

    def __init__(self, port, baud, next_frame, stand_still, on_frame=None, on_event=None,
                 backoff_initial=0.05, backoff_max=0.5, period=protocol.PULSE_PERIOD,
                 realtime_priority=0, clock=time.monotonic):
        self.port = port
        self.realtime_priority = realtime_priority   # SCHED_FIFO priority of the thread; 0 off
        self.baud = protocol.check_baud(baud)
        self.next_frame = next_frame        # next_frame(now) -> Frame
        self.stand_still = stand_still
        self.on_frame = on_frame            # on_frame(frame, t_sent) once the Stamp ACKed it
        self.on_event = on_event            # on_event(level, message)
        self.backoff_initial = backoff_initial
        self.backoff_max = backoff_max
        self.period = period
        self.clock = clock
        self.ready_usable = protocol.LISTEN_MS / 1000 - READY_MARGIN
        self.final_stand_still_sent = False
        self._stop = threading.Event()
        self._thread = None
        self._lock = threading.Lock()
        self._seq = 0
        self._pending = None     # (frame, seq, t_sent) sent but not yet ACKed: sent again
        self._stats = {
            'link_state': 'disconnected', 'frames_sent': 0, 'retries': 0, 'rejected': 0,
            'missed': 0, 'reconnects': 0, 'stamp_resets': 0, 'late_frames': 0,
            'garbage_bytes': 0, 'echo_mismatches': 0, 'last_error': '', 'last_error_age': -1.0,
        }
        self._error_t = None
        self._last_logged = None

    # --- control
    def start(self):
        if self._thread is None:
            self._thread = threading.Thread(target=self._run, name='stamp_link', daemon=True)
            self._thread.start()

    def stop(self, timeout=2.0):
        """Send one stand-still frame (if the Stamp is there), close the port, end the thread."""
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout)
            self._thread = None

    def stats(self) -> dict:
        with self._lock:
            stats = dict(self._stats)
            if self._error_t is not None:
                stats['last_error_age'] = round(self.clock() - self._error_t, 3)
            return stats

    # --- bookkeeping
    def _count(self, key, n=1):
        with self._lock:
            self._stats[key] += n

    def _state(self, state):
        with self._lock:
            changed = self._stats['link_state'] != state
            self._stats['link_state'] = state
        if changed:
            self._event('info', f'link {state} ({self.port})')

    def _error(self, message, state=None):
        with self._lock:
            self._stats['last_error'] = message
            self._error_t = self.clock()
        if state:
            self._state(state)
        if message != self._last_logged:  # one log line per distinct error, not per retry
            self._last_logged = message
            self._event('warn', message)

    def _event(self, level, message):
        if self.on_event is not None:
            self._callback(self.on_event, level, message)

    def _callback(self, function, *args):
        try:
            function(*args)
        except Exception as exc:  # noqa: BLE001 - a callback's bug must not stop the clock
            print(f'stamp_link: callback {function.__name__} failed: {exc!r}', file=sys.stderr)

    # --- the thread
    def _run(self):
        if self.realtime_priority:
            error = set_realtime(self.realtime_priority)
            if error:
                self._event('info', f'frame clock without real-time priority: {error}')
        backoff = self.backoff_initial
        sessions = 0
        while not self._stop.is_set():
            try:
                ser = self._open()
            except (OSError, ValueError) as exc:
                self._error(f'cannot open {self.port}: {exc}', 'disconnected')
                self._stop.wait(backoff)
                backoff = min(backoff * 2, self.backoff_max)
                continue
            backoff = self.backoff_initial
            if sessions:
                self._count('reconnects')
            sessions += 1
            self._last_logged = None
            try:
                self._session(ser)
            except OSError as exc:
                self._error(f'serial link lost: {exc}', 'disconnected')
            finally:
                try:
                    ser.close()
                except OSError:
                    pass
        self._state('stopped')

    def _open(self):
        ser = serial.Serial()
        ser.port = self.port
        ser.baudrate = self.baud
        ser.bytesize, ser.parity, ser.stopbits = serial.EIGHTBITS, serial.PARITY_NONE, 1
        ser.timeout = 0
        ser.write_timeout = 0.2
        ser.exclusive = True
        ser.xonxoff = ser.rtscts = ser.dsrdtr = False
        ser.dtr = False   # set before open: pyserial applies them as the port opens
        ser.rts = False
        ser.open()
        try:
            ser.set_low_latency_mode(True)   # USB adapters: 1 ms latency timer, not 16 ms
        except (AttributeError, ValueError, OSError):
            pass                             # a pty or a native UART has none
        ser.reset_input_buffer()             # a status queued before we opened is stale
        return ser

    def _session(self, ser):
        self._state('connecting')
        self._ser, self._fd = ser, ser.fileno()
        self._parser = protocol.ReplyParser()
        self._replies = collections.deque()
        ready_t = None
        last_ready = self.clock()
        deadline = None
        while not self._stop.is_set():
            if ready_t is None:
                ready_t = self._take_ready(POLL)
                if ready_t is None:
                    if self.clock() - last_ready > READY_TIMEOUT:
                        self._error(f'no READY from the Stamp for {READY_TIMEOUT:g} s',
                                    'stamp_silent')
                        last_ready = self.clock()
                    continue
                last_ready = ready_t
            now = self.clock()
            if deadline is None or deadline < now - self.period:
                deadline = now   # first frame, or a whole pulse behind: restart the clock
            if max(deadline, now) - ready_t > self.ready_usable:
                ready_t = None   # its listen window will have closed: wait for the next READY
                continue
            self._sleep_until(deadline)
            t_sent = self._send(deadline)
            ready_t = None
            deadline += self.period
            if deadline < t_sent + self.period / 2:
                deadline = t_sent + self.period   # late: never squeeze the next pulse
        self._final_stand_still()

    def _send(self, deadline):
        """Send the pending frame again, or the source's next; returns the send time."""
        t_sent = self.clock()
        if self._pending is None:
            self._pending = (self.next_frame(t_sent), self._seq, t_sent)
        frame, seq, _ = self._pending
        if t_sent - deadline > LATE:
            self._count('late_frames')
        data = protocol.encode_frame(seq, frame.servos)
        self._ser.write(data)
        self._parser.sent(data)
        return t_sent

    def _status(self, reply):
        """Settle the pending frame from a status: ACKed (done), or not taken (send again)."""
        flags, last = reply.value, reply.last
        if flags & protocol.READY_BOOT:
            self._count('stamp_resets')
            self._event('info', 'Stamp (re)started: status with the boot flag')
        if self._pending is None:
            if last == self._seq:
                self._seq = (self._seq + 1) % protocol.SEQ_MODULO  # never a seq it holds
            return
        frame, seq, t_sent = self._pending
        if last == seq:
            self._pending = None
            self._seq = (seq + 1) % protocol.SEQ_MODULO
            self._count('frames_sent')
            self._state('up')
            if self.on_frame is not None:
                self._callback(self.on_frame, frame, t_sent)
            return
        self._count('retries')
        if flags & protocol.READY_BOOT:
            self._error(f'Stamp restarted before frame seq {seq} ran: sending it again')
        elif flags & protocol.READY_REJECTED:
            self._count('rejected')
            self._error(f'Stamp rejected frame seq {seq} (framing or checksum): sending again')
        elif flags & protocol.READY_MISSED:
            self._count('missed')
            self._error(f'Stamp missed frame seq {seq}: sending again')
        else:
            self._error(f'no ACK of frame seq {seq} in the status: sending again')

    def _final_stand_still(self):
        """Ctrl-C: leave the robot standing. A few tries within ~0.3 s, then give up."""
        end = self.clock() + 0.3
        ready_t = self._take_ready(0.1)   # settles the frame in flight, if any
        # a fresh seq: the Stamp may yet report the frame in flight as executed
        seq = self._seq if self._pending is None else (self._pending[1] + 1) % protocol.SEQ_MODULO
        self._pending = (Frame(self.stand_still, 0, 0, 'shutdown'), seq, self.clock())
        while ready_t is not None and self.clock() < end:
            self._send(self.clock())
            ready_t = self._take_ready(0.1)
            if self._pending is None:
                self.final_stand_still_sent = True
                return

    # --- reading
    def _poll(self, timeout):
        """Read what arrives within `timeout` into the reply queue (echo dropped)."""
        if not self._replies:
            readable, _, _ = select.select([self._fd], [], [], max(0.0, timeout))
            if readable:
                data = self._ser.read(self._ser.in_waiting or 1)  # b'' never: pyserial raises
                t = self.clock()
                before = (self._parser.garbage_bytes, self._parser.echo_mismatches)
                self._replies.extend(self._parser.feed(data, t))
                self._count('garbage_bytes', self._parser.garbage_bytes - before[0])
                self._count('echo_mismatches', self._parser.echo_mismatches - before[1])

    def _take_ready(self, timeout):
        """Time of the newest status within `timeout` (each one settles the pending frame)."""
        end = self.clock() + timeout
        ready_t = None
        while True:
            self._poll(0 if ready_t is not None else end - self.clock())
            if not self._replies:
                if ready_t is not None or self.clock() >= end:
                    return ready_t
                continue
            reply = self._replies.popleft()
            if reply.kind == 'ready':
                self._status(reply)
                ready_t = reply.t

    def _sleep_until(self, deadline):
        sleep_until(deadline, self.clock)


def sleep_until(deadline, clock=time.monotonic):
    """Return at `deadline` (seconds of `clock`): sleep, then poll the clock for the last SPIN."""
    while True:
        remaining = deadline - clock()
        if remaining <= 0:
            return
        if remaining > SPIN:
            time.sleep(remaining - SPIN)


def set_realtime(priority: int) -> str:
    """Put the calling thread under SCHED_FIFO `priority`; '' on success, else why not."""
    try:
        os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(priority))
    except (AttributeError, OSError, ValueError) as exc:   # not Linux, or no CAP_SYS_NICE
        return str(exc)
    return ''
