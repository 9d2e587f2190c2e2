"""Wire protocol between the PC and the ServoBot's BASIC Stamp II (pure: no serial, no rclpy).

doc/hardware.md, "Wire protocol", gives what this module encodes and decodes: the exchange the
Stamp leads, the frame's bytes and checksum, the ACK and READY statuses; its "Timing budget"
gives the Stamp's timing that FIRMWARE_PATHS counts and pulse_period() derives. The constants
marked [protocol] in firmware/servobot_receiver.bs2 equal this module's, and every statement of
the firmware is counted in FIRMWARE_PATHS: test_protocol.py holds both.
"""
from dataclasses import dataclass
import math

SYNC = 0xE5
READY = 0xF0
READY_BOOT = 0x01      # first status after a reset (power-up, DTR, brown-out)
READY_MISSED = 0x02    # the previous listen window ended without a good frame
READY_REJECTED = 0x04  # ...because the frame in it failed its framing or checksum check
READY_BUMPER = 0x08    # the bumper switch was closed when the Stamp sent this status
READY_FLAGS = READY_BOOT | READY_MISSED | READY_REJECTED | READY_BUMPER
ACK = 0x80             # | seq of the last frame executed
# While the Stamp holds no frame (after a reset, or standing still once the link is lost) its
# lastSeq is IdleSeq = IDLE_SEQ | robot id, not a seq, so the ACK byte reads IDLE | robot id:
# the firmware names its robot at no cost in bytes or instructions. Firmware older than this
# holds NO_SEQ there instead, and its ACK byte reads ack_byte(NO_SEQ).
IDLE_SEQ = 0x40
IDLE = ACK | IDLE_SEQ  # 0xC0 | robot id
ROBOT_IDS = {'a': 0, 'b': 1}   # servobot_msgs/Chromosome ROBOT_A, ROBOT_B
SEQ_MODULO = 63        # frame seqs 0..62; 63 is NO_SEQ
DATA_MAX = 0x3F      # D1..D3 carry 6 bits each
CHECK_WEIGHTS = (1, 3, 5)
CHECK_OFFSET = 0x2B
FRAME_BYTES = 5
DATA_BYTES = FRAME_BYTES - 1

PULSE_PERIOD = 0.025     # s: one activation, the paper's "about 25 msec": the target period
LISTEN_MS = 40           # the Stamp's SERIN timeout, restarted by every byte it receives
LOST_LIMIT = 8           # pulses without a good frame before the Stamp stands still (~0.4 s)
NO_SEQ = 63              # the Stamp's last seq after a reset or a stand-still: none held
BAUD_RATES = (4800, 9600)  # rates whose exchange fits one pulse; the BS2 is reliable <= 9600
BAUDMODES = {4800: 16572, 9600: 16468}  # BS2 SERIN/SEROUT baudmode, 8N1 (pin 16 is inverted)
STOP_BITS = (1, 2)       # what the PC sends; the Stamp's SEROUT always sends one
DEFAULT_BAUD = 9600      # see doc/hardware.md, "Timing budget": 4800 cannot keep 25 ms
DEFAULT_STOP_BITS = 2    # Parallax's advice for a sender that is not a Stamp (Manual 2.2 p.411)

# --- The Stamp's timing: the one place that holds it (the emulator, pulse_period() and
# doc/hardware.md's budget table all come from here). Parallax gives 3000..4000 PBASIC
# instructions/s (Manual 1.8 p.316): 0.25..0.33 ms each. The budget uses the slow end.
STAMP_INSTRUCTION_S = 0.00033
STAMP_INSTRUCTION_FAST_S = 0.00025
PULSOUT_UNIT_S = 2e-6    # BS2 PULSOUT unit
# EdgeUnits in the firmware: PULSOUT's own set-up plus the OUTS that ends a width, about one
# instruction, taken off each timer pulse so that the widths come out right (trim on a scope).
EDGE_UNITS = 150
BACK_PULSE_US = 1000     # default full-back width (servo config back_pulse_us)
FORWARD_PULSE_US = 2000  # default full-forward width (servo config forward_pulse_us)
# USB adapter in low-latency mode: about one 1 ms USB frame each way between the Stamp's status
# and the PC's frame. Part of the pulse period on hardware; a pty has none.
LINK_LATENCY_S = 0.002
FTDI_DEFAULT_LATENCY_S = 0.016   # FTDI latency timer when low latency is not set

# Every statement of firmware/servobot_receiver.bs2's loop, per path, with its instruction count
# (a test holds each text equal to a line of the firmware). A statement counts 1; the two long
# frame checks count 2 each (7 and 8 operators, several times a typical statement). The line
# time of SEROUT/SERIN bytes and the PULSOUT widths come on top (stamp_time()).
FIRMWARE_PATHS = {
    # from the servo pulse's end until SERIN listens: sample the bumper, send the status
    'status': (('IF BumperPin = 0 THEN', 1), ('SEROUT SerialPin, Baud', 1)),
    'bumper_closed': (('flags = flags | FlagBumper', 1),),
    # after the status bytes, until SERIN samples the line: bytes that start sooner are lost
    'listen': (('flags = 0', 1), ('SERIN SerialPin, Baud', 1)),
    # a good new frame taken
    'accept': (('IF (seqIn >= NoSeq)', 2), ('IF checkIn <>', 2), ('IF seqIn = lastSeq', 1),
               ('servoPins = ((highIn << 6) | lowIn) ^ InvertMask', 1), ('lastSeq = seqIn', 1),
               ('lost = 0', 1), ('GOTO Pulse', 1)),
    # a resend of the frame held: back into SERIN, no status, no pulse
    'resend': (('IF (seqIn >= NoSeq)', 2), ('IF checkIn <>', 2), ('IF seqIn = lastSeq', 1),
               ('SERIN SerialPin, Baud', 1)),
    # a frame that failed its checks (worst case: the checksum, after the range check)
    'rejected': (('IF (seqIn >= NoSeq)', 2), ('IF checkIn <>', 2),
                 ('flags = FlagMissed | FlagRejected', 1), ('GOTO NotTaken', 1),
                 ('lost = lost + 1 MAX LostLimit', 1), ('IF lost >= LostLimit THEN', 1)),
    # SERIN timed out
    'missed': (('flags = FlagMissed', 1), ('lost = lost + 1 MAX LostLimit', 1),
               ('IF lost >= LostLimit THEN', 1)),
    'stand_still': (('servoPins = StandPins', 1), ('lastSeq = IdleSeq', 1)),
    # the twelve servo pulses, started together (plus the PULSOUT widths)
    'pulse': (('OUTS = $0FFF', 1), ('PULSOUT TimerPin, BackUnits - EdgeUnits', 1),
              ('OUTS = servoPins', 1), ('PULSOUT TimerPin, FwdUnits - BackUnits - EdgeUnits', 1),
              ('OUTS = 0', 1), ('GOTO Main', 1)),
    'init': (('OUTS = 0', 1), ('DIRS = $0FFF', 1), ('servoPins = StandPins', 1),
             ('lastSeq = IdleSeq', 1), ('flags = FlagBoot', 1), ('lost = 0', 1)),
}


def instructions(path: str) -> int:
    """Instruction count of one firmware path (a key of FIRMWARE_PATHS)."""
    return sum(count for _, count in FIRMWARE_PATHS[path])


def check_stop_bits(stop_bits, field: str = 'stop_bits') -> int:
    if isinstance(stop_bits, bool) or not isinstance(stop_bits, int) \
            or stop_bits not in STOP_BITS:
        raise ValueError(f'{field} must be 1 or 2, got {stop_bits!r}')
    return stop_bits


def pulsout_s(forward_pulse_us: int = FORWARD_PULSE_US) -> float:
    """Seconds the two timer PULSOUTs of one servo pulse take, besides their instructions."""
    return (forward_pulse_us / 2 - 2 * EDGE_UNITS) * PULSOUT_UNIT_S


def stamp_time(path: str, instruction_s: float = STAMP_INSTRUCTION_S,
               forward_pulse_us: int = FORWARD_PULSE_US) -> float:
    """Seconds the Stamp spends on one firmware path, line time of its bytes not included."""
    time = instructions(path) * instruction_s
    if path == 'pulse':
        time += pulsout_s(forward_pulse_us)
    return time


def stamp_loop(baud: int, stop_bits: int = DEFAULT_STOP_BITS,
               instruction_s: float = STAMP_INSTRUCTION_S, bumper_closed: bool = True,
               forward_pulse_us: int = FORWARD_PULSE_US) -> float:
    """Seconds of one accepted pulse when the PC answers each status at once (no USB delay).

    The status (2 bytes the Stamp sends at 8N1), the frame (5 bytes at the PC's stop bits), the
    checks, the servo pulse. With the bumper closed by default: the worst case.
    """
    paths = ('status', 'listen', 'accept', 'pulse') + (('bumper_closed',) if bumper_closed else ())
    busy = sum(stamp_time(p, instruction_s, forward_pulse_us) for p in paths)
    return busy + 2 * byte_time(baud, 1) + FRAME_BYTES * byte_time(baud, stop_bits)


def pulse_period(baud: int = DEFAULT_BAUD, stop_bits: int = DEFAULT_STOP_BITS,
                 forward_pulse_us: int = FORWARD_PULSE_US) -> float:
    """The pulse period the Stamp really keeps, s: 25 ms, or longer where a mode cannot.

    The Stamp's loop at the slow end of Parallax's instruction time, the bumper closed, plus a
    low-latency USB adapter's two 1 ms frames, rounded up to 0.1 ms. The bridge's frame clock,
    the emulator and the virtual lab use it.
    """
    check_baud(baud)
    check_stop_bits(stop_bits)
    need = stamp_loop(baud, stop_bits, forward_pulse_us=forward_pulse_us) + LINK_LATENCY_S
    return max(PULSE_PERIOD, math.ceil(round(need * 1e4, 6)) / 1e4)


def missed_pulse(baud: int, instruction_s: float = STAMP_INSTRUCTION_S) -> float:
    """Seconds of one pulse in which no frame came: SERIN's full timeout, then the servos."""
    busy = sum(stamp_time(p, instruction_s) for p in ('status', 'listen', 'missed', 'pulse'))
    return busy + 2 * byte_time(baud, 1) + LISTEN_MS / 1000


# The PC never starts a frame sooner than this after a status arrived: the Stamp needs it to
# get from its SEROUT into SERIN (a native UART with no USB delay could otherwise lose the SYNC).
LISTEN_DELAY_S = stamp_time('listen')


class ProtocolError(ValueError):
    """A frame that must not be executed; `reason` is 'framing', 'checksum' or 'truncated'."""

    def __init__(self, reason, message):
        super().__init__(f'{reason} error: {message}')
        self.reason = reason


def check_baud(baud, field: str = 'baud') -> int:
    if isinstance(baud, bool) or not isinstance(baud, int) or baud not in BAUD_RATES:
        raise ValueError(f'{field} must be one of {", ".join(map(str, BAUD_RATES))} '
                         f'(the BS2 is reliable at 9600 or lower and slower rates do not fit a '
                         f'{PULSE_PERIOD * 1000:g} ms pulse), got {baud!r}')
    return baud


def checksum(seq: int, high: int, low: int) -> int:
    return (CHECK_WEIGHTS[0] * seq + CHECK_WEIGHTS[1] * high + CHECK_WEIGHTS[2] * low
            + CHECK_OFFSET) & 0x7F


def encode_frame(seq: int, servos: int) -> bytes:
    """The 5 bytes that carry `servos` (0..4095) with sequence number `seq` (0..62)."""
    if not 0 <= seq < SEQ_MODULO:
        raise ValueError(f'seq = {seq} is out of range 0..{SEQ_MODULO - 1}')
    if isinstance(servos, bool) or not isinstance(servos, int) or not 0 <= servos <= 0xFFF:
        raise ValueError(f'servos must be an integer in 0..4095, got {servos!r}')
    high, low = servos >> 6, servos & DATA_MAX
    return bytes((SYNC, seq, high, low, checksum(seq, high, low)))


def decode_data(data) -> tuple:
    """(seq, servos) from the 4 bytes after SYNC, as the Stamp checks them; else ProtocolError."""
    data = bytes(data)
    if len(data) != DATA_BYTES:
        raise ProtocolError('truncated', f'frame data has {len(data)} bytes, needs {DATA_BYTES}')
    seq, high, low, check = data
    if seq >= NO_SEQ or max(high, low) > DATA_MAX or check > 0x7F:
        raise ProtocolError('framing', f'frame data {data.hex()} has a byte above its range '
                            f'(D1 < 0x{NO_SEQ:02X}, D2, D3 <= 0x{DATA_MAX:02X}, D4 <= 0x7F)')
    if checksum(seq, high, low) != check:
        raise ProtocolError('checksum', f'frame data {data.hex()}: checksum 0x{check:02X}, '
                            f'expected 0x{checksum(seq, high, low):02X}')
    return seq, (high << 6) | low


def decode_frame(frame) -> tuple:
    """(seq, servos) from exactly one 5-byte frame; else ProtocolError."""
    frame = bytes(frame)
    if len(frame) < FRAME_BYTES:
        raise ProtocolError('truncated', f'frame has {len(frame)} bytes, needs {FRAME_BYTES}')
    if len(frame) > FRAME_BYTES or frame[0] != SYNC:
        raise ProtocolError('framing', f'{frame.hex()} is not SYNC 0x{SYNC:02X} + 4 data bytes')
    return decode_data(frame[1:])


def ready_byte(flags: int = 0) -> int:
    return READY | (flags & READY_FLAGS)


def valid_flags(flags: int) -> bool:
    """Whether the firmware can send these READY flags (0xFF, line noise, it never sends).

    BOOT comes only with the first status, never with MISSED or REJECTED; REJECTED only with
    MISSED. BUMPER goes with any of them.
    """
    flags &= ~READY_BUMPER
    return flags in (0, READY_BOOT, READY_MISSED, READY_MISSED | READY_REJECTED)


def ack_byte(seq: int) -> int:
    return ACK | (seq & DATA_MAX)


def idle_seq(robot: str) -> int:
    """The firmware's IdleSeq of `robot` ('a' or 'b')."""
    return IDLE_SEQ | ROBOT_IDS[robot]


def status_ack(last_seq: int) -> int:
    """The first status byte as the firmware sends it: AckBase | lastSeq (a seq, NO_SEQ or
    an IdleSeq)."""
    return ACK | last_seq


def robot_of_id(robot_id: int) -> str:
    """'a' or 'b' of a robot id the firmware reported."""
    return {v: k for k, v in ROBOT_IDS.items()}[robot_id]


@dataclass(frozen=True)
class Received:
    """What the Stamp's SERIN produced: a frame, or why it was rejected (error)."""
    seq: int = -1
    servos: int = -1
    error: str = ''


class FrameReceiver:
    """The Stamp side of SERIN [WAIT(SYNC), D1, D2, D3, D4]: feed bytes, get a result per frame.

    Bytes before SYNC are skipped (that is the resynchronisation). After SYNC the next four
    bytes are the frame, whatever they are, as SERIN stores them; they are then checked.
    """

    def __init__(self):
        self.reset()

    def reset(self):
        self._buf = None
        self.skipped = 0

    @property
    def in_frame(self) -> bool:
        return self._buf is not None

    def feed(self, byte: int):
        """Return a Received once four bytes followed a SYNC, else None."""
        if self._buf is None:
            if byte == SYNC:
                self._buf = bytearray()
            else:
                self.skipped += 1
            return None
        self._buf.append(byte)
        if len(self._buf) < DATA_BYTES:
            return None
        data, self._buf = bytes(self._buf), None
        try:
            seq, servos = decode_data(data)
        except ProtocolError as exc:
            return Received(error=exc.reason)
        return Received(seq=seq, servos=servos)


@dataclass(frozen=True)
class Reply:
    """A status from the Stamp, or a garbage byte, as the PC sees it.

    kind 'ready': value = READY flags, last = the seq of the ACK right before it (None if that
    byte was missing or garbled, or the status is a BOOT one, or the Stamp holds no frame);
    robot = the robot id the Stamp reported in place of the ACK ('a', 'b'; None if it did
    not: it holds a frame, or its firmware predates the id); kind 'garbage': value = the byte.
    """
    kind: str
    value: int
    t: float
    last: int = None
    robot: str = None


class ReplyParser:
    """The PC side: turn received bytes into statuses, dropping the echo of the PC's own bytes.

    Echo bytes (SYNC and data bytes < 0x80) are checked against what was sent, in order, so a
    corrupted echo shows up in `echo_mismatches`; they never become replies.
    """

    def __init__(self):
        self._expected = bytearray()
        self._ack = None
        self._robot = None
        self.echo_bytes = 0
        self.echo_mismatches = 0
        self.garbage_bytes = 0

    def sent(self, data: bytes):
        """Record bytes the PC wrote, whose echo will come back."""
        self._expected.extend(data)
        del self._expected[:-4 * FRAME_BYTES]  # a lost echo must not grow this forever

    def feed(self, data: bytes, t: float) -> list:
        replies = []
        for byte in data:
            if byte < 0x80 or byte == SYNC:
                self.echo_bytes += 1
                if self._expected and self._expected[0] == byte:
                    del self._expected[0]
                else:
                    self.echo_mismatches += 1
                    if byte in self._expected:  # skip the echo bytes that went missing
                        del self._expected[:self._expected.index(byte) + 1]
            elif byte & 0xC0 == ACK:
                self._ack, self._robot = byte & DATA_MAX, None
            elif byte - IDLE in ROBOT_IDS.values():
                self._ack, self._robot = None, robot_of_id(byte - IDLE)
            elif byte & ~READY_FLAGS == READY and valid_flags(byte & READY_FLAGS):
                flags = byte & READY_FLAGS
                last = None if flags & READY_BOOT else self._ack
                replies.append(Reply('ready', flags, t, last, self._robot))
                self._ack = self._robot = None
            else:
                self.garbage_bytes += 1
                self._ack = self._robot = None
                replies.append(Reply('garbage', byte, t))
        return replies


def byte_time(baud: int, stop_bits: int = 1) -> float:
    """Seconds one byte occupies the line: start bit, 8 data bits, `stop_bits` stop bits."""
    return (9 + stop_bits) / baud


def exchange_budget(baud: int, stop_bits: int = DEFAULT_STOP_BITS,
                    instruction_s: float = STAMP_INSTRUCTION_S) -> dict:
    """One pulse's line and Stamp time, in ms (doc/hardware.md's timing-budget table)."""
    ms = 1000
    frame = FRAME_BYTES * byte_time(baud, stop_bits) * ms
    status = 2 * byte_time(baud, 1) * ms
    instr = sum(instructions(p) for p in ('status', 'bumper_closed', 'listen', 'accept', 'pulse'))
    loop = stamp_loop(baud, stop_bits, instruction_s) * ms
    need = loop + LINK_LATENCY_S * ms
    return {
        'baud': baud,
        'stop_bits': stop_bits,
        'byte_ms': byte_time(baud, stop_bits) * ms,
        'frame_ms': frame,
        'status_ms': status,
        'instructions': instr,
        'instructions_ms': instr * instruction_s * ms,
        'pulsout_ms': pulsout_s() * ms,
        'stamp_loop_ms': loop,
        'usb_ms': LINK_LATENCY_S * ms,
        'needed_ms': need,
        'slack_ms': PULSE_PERIOD * ms - need,
        'pulse_period_ms': max(PULSE_PERIOD * ms, math.ceil(round(need * 10, 6)) / 10),
        'missed_pulse_ms': missed_pulse(baud, instruction_s) * ms,
    }
