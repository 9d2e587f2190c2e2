"""The PC end of the Stamp link: serial I/O in its own thread, the frame clock, faults.

No rclpy here: the node passes callbacks. Per pulse the thread waits for the Stamp's status
(ACK last_seq + READY), sleeps to the pulse's deadline and sends one frame. The next status says
whether the Stamp executed it (ACK = its seq); if not, the same frame goes again with the same
seq, which the Stamp never runs twice.

The deadlines lie on a fixed grid, anchor + k * period (time.monotonic): a late frame loses its
pulse but never shifts the ones after it, and set_anchor() puts a shared start time on the grid,
so that two bridges pulse at the same instants. The period is protocol.pulse_period(baud,
stop_bits): 25 ms, or what a slower mode really keeps.

Opening the port resets the Stamp (Linux raises DTR at every open), so the link opens it as
rarely as it can: it takes a UUCP lock file (/run/lock/LCK..ttyUSB0) before it opens, and never
opens a port another bridge or terminal holds; it opens with DTR and RTS set low, exclusively.
On a serial error (an OSError, or the termios.error that pyserial lets out of open() when an
adapter bounces) the port is closed and reopened with exponential backoff, and the frame source
resumes where it was. Any other exception in the thread is a fault: reported (state 'fault',
ERROR in the node's diagnostics) and the thread's loop restarts with backoff; it never dies
with the state still reading 'up'.
"""
import collections
import errno
import fcntl
import math
import os
import select
import sys
import tempfile
import termios
import threading
import time
import traceback

import serial

from . import protocol
from .commands import Frame

READY_TIMEOUT = 0.25   # s without a READY before the link counts as 'stamp_silent'
RETRY_LOG_INTERVAL = 10.0   # s: re-sent frames are logged as one count per interval
FINAL_TRIES = 3        # stop(): stand-still frames sent, or READY waits in vain, at most
READY_MARGIN = 0.008   # s: a READY older than LISTEN_MS minus this (and the latency) waits
POLL = 0.01            # s: longest blocking read, so stop() is seen promptly
SPIN = 0.001           # s before a deadline spent polling the clock instead of sleeping
LATE = 0.002           # s after its deadline a frame counts as late
LOCK_DIRS = ('/run/lock', '/var/lock')   # UUCP lock files, as minicom and screen use them
STATES_ERROR = ('disconnected', 'busy', 'fault', 'dead', 'wrong_robot')
WRONG_ROBOT_STATUSES = 2   # statuses in a row naming another robot: a swapped cable, not noise


class RetryLog:
    """Re-sent frames, logged so that they never drown the rest: the first of a quiet spell
    as it is, then one line a `interval` with their count and why ("12 frames re-sent in the
    last 10 s: 11 missed by the Stamp, 1 rejected")."""

    def __init__(self, interval=RETRY_LOG_INTERVAL):
        self.interval = interval
        self._since = None   # start of the current window; None: quiet
        self._why = collections.Counter()

    def retry(self, why, message, now):
        """A frame goes again (`why`: a short reason); the line to log now, or None."""
        if self._since is None:
            self._since = now
            return f'{message} (more re-sends are counted, one line per {self.interval:g} s)'
        self._why[why] += 1
        return self.flush(now)

    def flush(self, now):
        """The count of the window once it is over (None if not over, or nothing to say)."""
        if self._since is None or now - self._since < self.interval:
            return None
        count = sum(self._why.values())
        if not count:
            self._since = None
            return None
        why = ', '.join(f'{n} {reason}' for reason, n in self._why.most_common())
        line = f'{count} frame{"s" * (count != 1)} re-sent in the last {now - self._since:.0f} ' \
               f's: {why}'
        self._since, self._why = now, collections.Counter()
        return line


class StampLink:
    """Keeps frames flowing to a BASIC Stamp on `port` until stop()."""

    def __init__(self, port, baud, next_frame, stand_still, on_frame=None, on_event=None,
                 backoff_initial=0.05, backoff_max=0.5, period=None,
                 realtime_priority=0, clock=time.monotonic,
                 stop_bits=protocol.DEFAULT_STOP_BITS, on_status=None,
                 lock_dir=None, robot=None):
        self.port = port
        self.robot = robot     # 'a', 'b': the robot whose firmware the Stamp must run; None
        self._other = None     # the other robot a status just named: no frame goes meanwhile
        self._wrong = 0        # statuses in a row that named it
        self._unnamed_warned = False
        self.realtime_priority = realtime_priority   # SCHED_FIFO priority of the thread; 0 off
        self.baud = protocol.check_baud(baud)
        self.stop_bits = protocol.check_stop_bits(stop_bits)
        self.next_frame = next_frame        # next_frame(now) -> Frame
        self.stand_still = stand_still
        self.on_frame = on_frame            # on_frame(frame, t_sent) once the Stamp ACKed it
        self.on_event = on_event            # on_event(level, message); level info/warn/error
        self.on_status = on_status          # on_status(flags, t) for every READY (the bumper)
        self.backoff_initial = backoff_initial
        self.backoff_max = backoff_max
        self.period = protocol.pulse_period(baud, stop_bits) if period is None else period
        self.clock = clock
        self.lock_dir = lock_dir
        self.latency = 0.0       # the adapter's latency as the link believes it, s
        self.final_stand_still_sent = False
        self._anchor = None      # the pulse grid: anchor + k * period
        self._stop = threading.Event()
        self._thread = None
        self._lock = threading.Lock()
        self._seq = 0
        self._pending = None     # (frame, seq, t_sent) sent but not yet ACKed: sent again
        self._fresh_open = False
        self._port_lock = None
        self._stats = {
            'link_state': 'disconnected', 'frames_sent': 0, 'retries': 0, 'rejected': 0,
            'missed': 0, 'reconnects': 0, 'stamp_resets': 0, 'late_frames': 0,
            'garbage_bytes': 0, 'echo_mismatches': 0, 'last_error': '', 'last_error_age': -1.0,
            'faults': 0, 'last_fault': '', 'last_fault_age': -1.0, 'low_latency': 'not open',
        }
        self._error_t = None
        self._fault_t = None
        self._last_logged = None
        self._retry_log = RetryLog()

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

    @property
    def alive(self) -> bool:
        return self._thread is not None and self._thread.is_alive()

    def set_anchor(self, t: float):
        """Put the monotonic time `t` on the pulse grid (a shared start time)."""
        self._anchor = float(t)

    def grid_at_or_after(self, t: float) -> float:
        """The first pulse deadline at or after `t` on the current grid."""
        anchor = self._anchor if self._anchor is not None else t
        k = math.ceil(round((t - anchor) / self.period, 9))
        return anchor + k * self.period

    def stats(self) -> dict:
        with self._lock:
            stats = dict(self._stats)
            now = self.clock()
            if self._error_t is not None:
                stats['last_error_age'] = round(now - self._error_t, 3)
            if self._fault_t is not None:
                stats['last_fault_age'] = round(now - self._fault_t, 3)
            return stats

    # --- bookkeeping
    def _count(self, key, n=1):
        with self._lock:
            self._stats[key] += n

    def _set(self, key, value):
        with self._lock:
            self._stats[key] = value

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

    def _retry(self, why, message):
        """A frame goes again: in the stats at once, in the log as RetryLog says."""
        now = self.clock()
        with self._lock:
            self._stats['last_error'] = message
            self._error_t = now
        line = self._retry_log.retry(why, message, now)
        if line is not None:
            self._event('warn', line)

    def _fault(self, exc, state='fault'):
        """An exception nothing expected: say where, in the state, the stats and the log."""
        where = traceback.extract_tb(exc.__traceback__)[-1] if exc.__traceback__ else None
        at = f' at {os.path.basename(where.filename)}:{where.lineno}' if where else ''
        message = f'link thread fault: {type(exc).__name__}: {exc}{at}'
        with self._lock:
            self._stats['faults'] += 1
            self._stats['last_fault'] = message
            self._fault_t = self.clock()
        self._state(state)
        self._event('error', message + ('; restarting' if state == 'fault' else ''))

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
        try:
            self._sessions()
        except BaseException as exc:   # not even this may end the thread silently
            self._fault(exc, 'dead')
            raise
        finally:
            self._release_port()
        self._state('stopped')

    def _sessions(self):
        backoff = self.backoff_initial
        sessions = 0
        while not self._stop.is_set():
            try:
                busy = self._lock_port()
                if busy:
                    self._error(busy, 'busy')
                    ser = None
                else:
                    ser = self._open()
            except (OSError, ValueError, termios.error) as exc:
                self._error(f'cannot open {self.port}: {_reason(exc)}', 'disconnected')
                ser = None
            except Exception as exc:  # noqa: BLE001 - reported as a fault, then retried
                self._fault(exc)
                ser = None
            if ser is None:
                self._stop.wait(backoff)
                backoff = min(backoff * 2, self.backoff_max)
                continue
            if sessions:
                self._count('reconnects')
            sessions += 1
            self._last_logged = None
            clean = False
            try:
                self._session(ser)
                clean = True
            except (OSError, termios.error) as exc:
                self._error(f'serial link lost: {_reason(exc)}', 'disconnected')
            except Exception as exc:  # noqa: BLE001 - reported as a fault, then restarted
                self._fault(exc)
            finally:
                try:
                    ser.close()
                except (OSError, termios.error):
                    pass
            if clean:
                backoff = self.backoff_initial
            else:
                self._stop.wait(backoff)
                backoff = min(backoff * 2, self.backoff_max)

    # --- the port
    def _lock_port(self) -> str:
        """Take the port's UUCP lock; '' if held, else why not (another process has it)."""
        device = os.path.realpath(self.port)
        if self._port_lock is not None:
            if self._port_lock.device == device:
                return ''
            self._release_port()
        lock = PortLock(device, self.lock_dir)
        holder = lock.acquire()
        if holder:
            return (f'{self.port} is in use ({holder}): not opening it, since every open '
                    'resets the Stamp (DTR)')
        self._port_lock = lock
        return ''

    def _release_port(self):
        if self._port_lock is not None:
            self._port_lock.release()
            self._port_lock = None

    def _open(self):
        ser = serial.Serial()
        ser.port = self.port
        ser.baudrate = self.baud
        ser.bytesize, ser.parity = serial.EIGHTBITS, serial.PARITY_NONE
        ser.stopbits = serial.STOPBITS_TWO if self.stop_bits == 2 else serial.STOPBITS_ONE
        ser.timeout = 0
        ser.write_timeout = 0.2
        ser.exclusive = True
        ser.xonxoff = ser.rtscts = ser.dsrdtr = False
        ser.dtr = False   # set before open: pyserial clears them right after the kernel's open
        ser.rts = False
        ser.open()
        try:
            self._set_low_latency(ser)
            ser.reset_input_buffer()             # a status queued before we opened is stale
        except BaseException:
            ser.close()
            raise
        return ser

    def _set_low_latency(self, ser):
        """USB adapters: 1 ms latency timer instead of FTDI's 16 ms; say so if it fails."""
        try:
            ser.set_low_latency_mode(True)
        except (AttributeError, NotImplementedError, ValueError, OSError) as exc:
            if is_pty(self.port):
                self.latency = 0.0
                self._set('low_latency', 'n/a (pty)')
                return
            self.latency = adapter_latency(self.port, protocol.FTDI_DEFAULT_LATENCY_S)
            state = f'failed ({_reason(exc)}); adapter latency {self.latency * 1000:g} ms'
            self._set('low_latency', state)
            self._error(f'could not set low-latency mode on {self.port}: {_reason(exc)}. The '
                        f"adapter holds the Stamp's replies up to {self.latency * 1000:g} ms: "
                        'expect late pulses (doc/hardware.md, "USB latency")')
            return
        self.latency = adapter_latency(self.port, 0.001)
        self._set('low_latency', f'on ({self.latency * 1000:g} ms)')

    # --- one session on an open port
    def _session(self, ser):
        self._state('connecting')
        self._ser, self._fd = ser, ser.fileno()
        self._parser = protocol.ReplyParser()
        self._replies = collections.deque()
        self._fresh_open = True
        self._other, self._wrong, self._unnamed_warned = None, 0, False
        usable = protocol.LISTEN_MS / 1000 - READY_MARGIN - self.latency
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
            if self._other is not None:
                ready_t = None   # another robot's Stamp: never drive it
                continue
            now = self.clock()
            if self._anchor is None:
                self._anchor = now
            if deadline is None or deadline < now - self.period:
                deadline = self.grid_at_or_after(now - LATE)   # (re)start: the grid's next
            send_at = max(deadline, ready_t + protocol.LISTEN_DELAY_S)
            if max(send_at, now) - ready_t > usable:
                ready_t = None   # its listen window will have closed: wait for the next READY
                continue
            self._sleep_until(send_at)
            t_sent = self._send(deadline)
            ready_t = None
            deadline = self.grid_at_or_after(t_sent + self.period / 2)  # never squeeze a pulse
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
        self._check_robot(reply)
        if self.on_status is not None:
            self._callback(self.on_status, flags, reply.t)
        if flags & protocol.READY_BOOT:
            self._count('stamp_resets')
            if self._fresh_open:
                self._event('info', 'Stamp reset by opening the port (DTR), as expected')
            else:
                self._error('Stamp restarted while the port was open (brown-out, reset button '
                            'or a DTR glitch): its RAM is cleared, the frame in flight goes '
                            'again')
        self._fresh_open = False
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
            line = self._retry_log.flush(self.clock())
            if line is not None:
                self._event('warn', line)
            if self.on_frame is not None:
                self._callback(self.on_frame, frame, t_sent)
            return
        self._count('retries')
        if flags & protocol.READY_BOOT:
            self._retry('after a Stamp restart', f'Stamp restarted before frame seq {seq} was '
                        'acknowledged: sending it again')
        elif flags & protocol.READY_REJECTED:
            self._count('rejected')
            self._retry('rejected (framing or checksum)', f'Stamp rejected frame seq {seq} '
                        '(framing or checksum): sending again')
        elif flags & protocol.READY_MISSED:
            self._count('missed')
            self._retry('missed by the Stamp', f'Stamp missed frame seq {seq}: sending again')
        else:
            self._retry('not acknowledged', f'no ACK of frame seq {seq} in the status: '
                        'sending again')

    def _check_robot(self, reply):
        """The robot id a status carries while the Stamp holds no frame: another robot's is a
        swapped cable, and nothing is sent to it; none at all is firmware older than the id."""
        if self.robot is None:
            return
        if reply.robot is None:
            idle = reply.value & protocol.READY_BOOT or reply.last == protocol.NO_SEQ
            if idle and not self._unnamed_warned:
                self._unnamed_warned = True
                self._event('warn', f'the Stamp on {self.port} reports no robot id (firmware '
                            'older than the id): not checked that it is robot '
                            f'{self.robot}; load it with `stamp_firmware --robot {self.robot}`')
            return
        if reply.robot == self.robot:
            if self._other is not None:
                self._event('info', f'the Stamp on {self.port} is robot {self.robot} again')
            self._other, self._wrong = None, 0
            return
        self._other = reply.robot
        self._wrong += 1
        if self._wrong == WRONG_ROBOT_STATUSES:
            self._pending = None   # never sent to the right robot later as if it were due
            self._error(f"the Stamp on {self.port} runs robot {reply.robot}'s firmware, but "
                        f'this bridge drives robot {self.robot}: swapped cables? Not driving '
                        f"it (connect robot {self.robot}'s Stamp, or run this bridge with "
                        f'--robot {reply.robot})', 'wrong_robot')

    def _final_stand_still(self):
        """Ctrl-C: leave the robot standing. Up to FINAL_TRIES sends of a stand-still frame,
        each after a READY; the Stamp counts as gone after FINAL_TRIES waits of READY_TIMEOUT
        that found no READY. Counted in tries, not on one deadline: a thread the host holds up
        (the GIL, a loaded machine) finds the READYs that came meanwhile in the port and still
        tries. At most FINAL_TRIES waits in vain and FINAL_TRIES sends, each after a READY:
        about a second, well within stop()'s join."""
        if self._other is not None:
            return   # another robot's Stamp: it stands by itself, and is not ours to drive
        silences = tries = 0
        ready_t = self._take_ready(READY_TIMEOUT)   # settles the frame in flight, if any
        # a fresh seq: the Stamp may yet report the frame in flight as executed
        seq = self._seq if self._pending is None else (self._pending[1] + 1) % protocol.SEQ_MODULO
        self._pending = (Frame(self.stand_still, 0, 0, 'shutdown'), seq, self.clock())
        while tries < FINAL_TRIES:
            if ready_t is None:   # no READY within READY_TIMEOUT (nothing waiting in the port)
                silences += 1
                if silences >= FINAL_TRIES:
                    return
                ready_t = self._take_ready(READY_TIMEOUT)
                continue
            self._sleep_until(ready_t + protocol.LISTEN_DELAY_S)
            self._send(self.clock())
            tries += 1
            ready_t = self._take_ready(READY_TIMEOUT)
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


def diagnostic_level(stats: dict, alive: bool = True, recent: float = 5.0) -> tuple:
    """('ok' | 'warn' | 'error', message) of a link's stats, for /diagnostics.

    ERROR: the port is gone, the thread faulted (for `recent` s after it) or is not running.
    WARN: not 'up', a serial error within `recent` s, or low latency could not be set.
    """
    state = stats['link_state']
    fault_age = stats.get('last_fault_age', -1.0)
    error_age = stats.get('last_error_age', -1.0)
    if not alive and state != 'stopped':
        return 'error', f'{state}: the link thread is not running'
    if state in STATES_ERROR or 0 <= fault_age < recent:
        detail = stats.get('last_fault') if 0 <= fault_age < recent else stats['last_error']
        return 'error', f'{state}: {detail}' if detail else state
    if state != 'up' or 0 <= error_age < recent:
        return 'warn', state + (f': {stats["last_error"]}' if 0 <= error_age < recent else '')
    if str(stats.get('low_latency', '')).startswith('failed'):
        return 'warn', f'{state}: low latency not set: {stats["low_latency"]}'
    return 'ok', state


class PortLock:
    """A UUCP lock file (LCK..ttyUSB0, the holder's pid in ASCII) held with flock.

    Held by a live process (by flock, or by the pid it names), it keeps this link from opening
    the port, and so from resetting a Stamp that another bridge drives. A lock file left by a
    dead process is taken over.
    """

    def __init__(self, device, lock_dir=None):
        self.device = device
        name = os.path.basename(device) if device.startswith('/dev/tty') \
            else device.strip('/').replace('/', '_')
        folder = lock_dir or next((d for d in LOCK_DIRS if os.access(d, os.W_OK)),
                                  tempfile.gettempdir())
        self.path = os.path.join(folder, f'LCK..{name}')
        self._fd = None

    def acquire(self) -> str:
        """'' when held now, else who holds it."""
        try:
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
        except OSError as exc:
            if exc.errno != errno.EACCES:
                return ''   # no lock folder to write to: go on unlocked
            try:   # another user's lock file: is its process alive?
                fd = os.open(self.path, os.O_RDONLY)
            except OSError:
                return ''
            pid = _read_pid(fd)
            os.close(fd)
            return f'locked by pid {pid} in {self.path}' if pid and _alive(pid) else ''
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            pid = _read_pid(fd)
            os.close(fd)
            return f'locked by pid {pid} in {self.path}' if pid else f'locked: {self.path}'
        pid = _read_pid(fd)
        if pid and pid != os.getpid() and _alive(pid):
            os.close(fd)
            return f'locked by pid {pid} in {self.path}'
        os.ftruncate(fd, 0)
        os.write(fd, f'{os.getpid():10d}\n'.encode())
        self._fd = fd
        return ''

    def release(self):
        if self._fd is None:
            return
        try:
            os.unlink(self.path)
        except OSError:
            pass
        os.close(self._fd)
        self._fd = None


def _read_pid(fd):
    try:
        return int(os.pread(fd, 32, 0).decode().strip() or 0)
    except (OSError, ValueError):
        return 0


def _alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _reason(exc) -> str:
    """One line for an OSError, termios.error or ValueError."""
    if isinstance(exc, termios.error) and len(exc.args) == 2:
        return f'termios: {exc.args[1]} (errno {exc.args[0]})'
    return str(exc) or type(exc).__name__


def is_pty(port) -> bool:
    return os.path.realpath(port).startswith('/dev/pts/')


def adapter_latency(port, default: float) -> float:
    """The USB adapter's latency timer from sysfs (ftdi_sio), s; `default` where it has none."""
    name = os.path.basename(os.path.realpath(port))
    try:
        with open(f'/sys/bus/usb-serial/devices/{name}/latency_timer') as f:
            return int(f.read().strip()) / 1000
    except (OSError, ValueError):
        return default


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
