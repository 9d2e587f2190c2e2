"""Wire protocol between the PC and the ServoBot's BASIC Stamp II (pure: no serial, no rclpy).

The Stamp has no receive buffer, so the Stamp leads every exchange. Each pulse:

    Stamp -> PC   ACK (0x80 | last_seq), READY (0xF0 | flags)   status; now inside SERIN
    PC -> Stamp   SYNC D1 D2 D3 D4 (5 bytes)                   one frame; the port echoes it
    Stamp         checks it, pulses the servos, loops to the status

ACK carries the sequence number of the last frame the Stamp executed, so the PC knows exactly
whether its frame was taken: it sends the next frame only after an ACK of the previous one, and
otherwise sends the same frame again. The Stamp ignores a frame whose seq equals the last one it
executed (it already holds that activation) and goes on listening, so a resend can never run a
frame twice, nor use up the window that the PC's next frame needs (which would leave the PC one
status behind for good): every frame is executed once, in order, one per pulse.
READY flags: BOOT (first status after a reset; its ACK means nothing), MISSED (the last listen
window got no good frame), REJECTED (it got a corrupted one).

Frame: SYNC = 0xE5, D1 = seq (0..62; 63 = NO_SEQ, "none held", is only ever an ACK),
D2 = servo bits 11..6, D3 = servo bits 5..0, D4 = (D1 + 3*D2 + 5*D3 + 0x2B) & 0x7F. Data bytes
are < 0x80 and every Stamp-to-PC byte is >= 0x80 and != SYNC, so the PC drops its own echo by
value, and the Stamp's SERIN WAIT(SYNC) skips garbage: resynchronisation is automatic at the next
frame. The checksum's weights are odd, so any single corrupted data byte is detected. The same
constants are in firmware/servobot_receiver.bs2; a test holds the two equal.
"""
from dataclasses import dataclass

SYNC = 0xE5
READY = 0xF0
READY_BOOT = 0x01      # first status after a reset (power-up, DTR, brown-out)
READY_MISSED = 0x02    # the previous listen window ended without a good frame
READY_REJECTED = 0x04  # ...because the frame in it failed its framing or checksum check
READY_FLAGS = READY_BOOT | READY_MISSED | READY_REJECTED
ACK = 0x80             # | seq of the last frame executed
SEQ_MODULO = 63        # frame seqs 0..62; 63 is NO_SEQ
DATA_MAX = 0x3F      # D1..D3 carry 6 bits each
CHECK_WEIGHTS = (1, 3, 5)
CHECK_OFFSET = 0x2B
FRAME_BYTES = 5
DATA_BYTES = FRAME_BYTES - 1

PULSE_PERIOD = 0.025     # s: one activation, the paper's "about 25 msec"
LISTEN_MS = 40           # the Stamp's SERIN timeout, restarted by every byte it receives
LOST_LIMIT = 8           # pulses without a good frame before the Stamp stands still (~0.35 s)
NO_SEQ = 63              # the Stamp's last seq after a reset or a stand-still: none held
BAUD_RATES = (4800, 9600)  # rates whose exchange fits one pulse; the BS2 is reliable <= 9600
BAUDMODES = {4800: 16572, 9600: 16468}  # BS2 SERIN/SEROUT baudmode, 8N1 (pin 16 is inverted)
BITS_PER_BYTE = 10       # 8N1: start + 8 data + stop
# Stamp time per pulse outside SERIN, besides its two SEROUT bytes: the servo pulse phase
# (2.0 ms full-forward pulse + ~0.3 ms of OUTS/PULSOUT tokens) and ~1 ms of interpreter work for
# the checksum and branches (BS2: ~0.15 ms a token). Estimates; see README.md, "Byte budget".
STAMP_PULSE_PHASE_S = 0.0023
STAMP_OVERHEAD_S = 0.0010


class ProtocolError(ValueError):
    """A frame that must not be executed; `reason` is 'framing', 'checksum' or 'truncated'."""

    def __init__(self, reason, message):
        super().__init__(f'{reason} error: {message}')
        self.reason = reason


def check_baud(baud) -> int:
    if isinstance(baud, bool) or not isinstance(baud, int) or baud not in BAUD_RATES:
        raise ValueError(f'baud must be one of {", ".join(map(str, BAUD_RATES))} '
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


def ack_byte(seq: int) -> int:
    return ACK | (seq & DATA_MAX)


@dataclass(frozen=True)
class Received:
    """What the Stamp's SERIN produced: a frame, or why it was rejected (error)."""
    seq: int = -1
    servos: int = -1
    error: str = ''


class FrameReceiver:
    """The Stamp side of SERIN [WAIT(SYNC), STR buf\\4]: feed bytes, get a result per frame.

    Bytes before SYNC are skipped (that is the resynchronisation). After SYNC the next four
    bytes are the frame, whatever they are, exactly like STR; they are then checked.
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
    byte was missing or garbled, or the status is a BOOT one); kind 'garbage': value = the byte.
    """
    kind: str
    value: int
    t: float
    last: int = None


class ReplyParser:
    """The PC side: turn received bytes into statuses, dropping the echo of the PC's own bytes.

    Echo bytes (SYNC and data bytes < 0x80) are checked against what was sent, in order, so a
    corrupted echo shows up in `echo_mismatches`; they never become replies.
    """

    def __init__(self):
        self._expected = bytearray()
        self._ack = None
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
                self._ack = byte & DATA_MAX
            elif byte & ~READY_FLAGS == READY:
                flags = byte & READY_FLAGS
                last = None if flags & READY_BOOT else self._ack
                replies.append(Reply('ready', flags, t, last))
                self._ack = None
            else:
                self.garbage_bytes += 1
                self._ack = None
                replies.append(Reply('garbage', byte, t))
        return replies


def byte_time(baud: int) -> float:
    """Seconds one 8N1 byte occupies the line."""
    return BITS_PER_BYTE / baud


def exchange_budget(baud: int) -> dict:
    """Line and Stamp time of one pulse's exchange, in ms (the README's byte-budget table)."""
    bt = byte_time(baud) * 1000
    line_bytes = 2 + FRAME_BYTES  # ACK + READY and the frame's echo: all on the Stamp's SOUT
    stamp_busy = 2 * bt + (STAMP_PULSE_PHASE_S + STAMP_OVERHEAD_S) * 1000
    frame = FRAME_BYTES * bt
    used = frame + stamp_busy
    return {
        'baud': baud,
        'byte_ms': bt,
        'frame_ms': frame,
        'pc_to_stamp_bytes': FRAME_BYTES,
        'stamp_to_pc_line_bytes': line_bytes,
        'stamp_to_pc_line_ms': line_bytes * bt,
        'total_line_bytes': FRAME_BYTES + line_bytes,
        'stamp_busy_ms': stamp_busy,
        'used_ms': used,
        'slack_ms': PULSE_PERIOD * 1000 - used,
    }
