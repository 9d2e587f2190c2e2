"""The wire protocol: encode/decode, corrupted and truncated input, resync, echo, the firmware."""
import pathlib
import re

import pytest

from servobot_bridge import frames, protocol
from servobot_bridge.protocol import FrameReceiver, ProtocolError, ReplyParser

PACKAGE = pathlib.Path(__file__).resolve().parent.parent
FIRMWARE = PACKAGE / 'firmware' / 'servobot_receiver.bs2'


def receive(data):
    receiver = FrameReceiver()
    return [r for r in (receiver.feed(b) for b in data) if r is not None]


def test_round_trip_every_activation():
    for servos in range(4096):
        seq = servos % protocol.SEQ_MODULO
        data = protocol.encode_frame(seq, servos)
        assert len(data) == protocol.FRAME_BYTES == 5
        assert data[0] == protocol.SYNC
        assert all(b <= 0x7F for b in data[1:]), 'data bytes never look like SYNC or a reply'
        assert protocol.decode_frame(data) == (seq, servos)
        assert receive(data) == [protocol.Received(seq=seq, servos=servos)]


def test_encode_rejects_out_of_range():
    for seq, servos in ((63, 0), (-1, 0), (0, 4096), (0, -1), (0, 1.5), (0, True)):
        with pytest.raises(ValueError):
            protocol.encode_frame(seq, servos)
    # seq 63 is NO_SEQ, "no frame held": it never names a frame, even with a good checksum
    data = bytes((protocol.SYNC, 63, 1, 2, protocol.checksum(63, 1, 2)))
    with pytest.raises(ProtocolError, match='framing'):
        protocol.decode_frame(data)


def test_every_single_corrupted_byte_is_caught():
    for servos in (0, 0b001000000000, 0b000001000000, 0xFFF, 0x5A5):
        data = protocol.encode_frame(servos % protocol.SEQ_MODULO, servos)
        for position in range(1, 5):
            for value in range(256):
                if value == data[position]:
                    continue
                bad = bytearray(data)
                bad[position] = value
                with pytest.raises(ProtocolError) as info:
                    protocol.decode_frame(bad)
                assert info.value.reason in ('checksum', 'framing')
                result = receive(bad)
                assert len(result) == 1 and result[0].error in ('checksum', 'framing')


def test_checksum_catches_swapped_bytes_and_stuck_lines():
    assert protocol.checksum(0, 0, 0) != 0   # a line stuck low is not a valid frame
    data = protocol.encode_frame(3, 0b011010010110)
    swapped = bytes((data[0], data[2], data[1], data[3], data[4]))
    with pytest.raises(ProtocolError, match='checksum'):
        protocol.decode_frame(swapped)
    with pytest.raises(ProtocolError, match='framing'):
        protocol.decode_frame(b'\xff' * 5)


def test_truncated_input():
    data = protocol.encode_frame(7, 0b100101101001)
    for n in range(5):
        with pytest.raises(ProtocolError) as info:
            protocol.decode_frame(data[:n])
        assert info.value.reason == 'truncated'
        assert receive(data[:n]) == []   # the Stamp is still waiting: its SERIN times out
    with pytest.raises(ProtocolError, match='framing'):
        protocol.decode_frame(data + b'\x00')


def test_resync_after_garbage_and_a_truncated_frame():
    first = protocol.encode_frame(1, 0x111)
    second = protocol.encode_frame(2, 0x222)
    third = protocol.encode_frame(3, 0x333)
    garbage = bytes((0x00, 0x7F, 0x42, 0xFF, 0xF0, 0x81))
    assert receive(garbage + first) == [protocol.Received(seq=1, servos=0x111)]
    # first truncated: the next SYNC lands inside it (framing), the one after that is clean
    results = receive(first[:3] + second + third)
    assert results[0].error == 'framing'
    assert results[-1] == protocol.Received(seq=3, servos=0x333)
    receiver = FrameReceiver()
    for b in garbage:
        receiver.feed(b)
    assert receiver.skipped == len(garbage) and not receiver.in_frame


def test_reply_parser_reads_statuses_and_drops_the_echo():
    parser = ReplyParser()
    frame = protocol.encode_frame(5, 0xABC)
    boot = bytes((protocol.ack_byte(protocol.NO_SEQ), protocol.ready_byte(protocol.READY_BOOT)))
    status = bytes((protocol.ack_byte(5), protocol.ready_byte()))
    missed = bytes((protocol.ack_byte(4), protocol.ready_byte(protocol.READY_MISSED)))
    parser.sent(frame)
    replies = parser.feed(boot + frame + status + missed + bytes((0xD7,)), 1.0)
    assert [(r.kind, r.value, r.last) for r in replies] == [
        ('ready', protocol.READY_BOOT, None),     # after a reset the ACK means nothing
        ('ready', 0, 5),
        ('ready', protocol.READY_MISSED, 4),
        ('garbage', 0xD7, None)]
    assert parser.echo_bytes == 5 and parser.echo_mismatches == 0 and parser.garbage_bytes == 1
    # a status whose ACK was lost or garbled names no frame: the PC then sends its frame again
    replies = parser.feed(bytes((protocol.ready_byte(),)), 2.0)
    assert replies[0].last is None
    replies = parser.feed(bytes((protocol.ack_byte(7), 0xD0, protocol.ready_byte())), 2.0)
    assert replies[-1].last is None
    parser.sent(protocol.encode_frame(6, 0x001))
    parser.feed(protocol.encode_frame(6, 0x002), 2.0)   # a corrupted echo
    assert parser.echo_mismatches >= 1


def test_reply_parser_reads_the_bumper_flag():
    parser = ReplyParser()
    status = bytes((protocol.ack_byte(5), protocol.ready_byte(protocol.READY_BUMPER)))
    boot = bytes((protocol.ack_byte(protocol.NO_SEQ),
                  protocol.ready_byte(protocol.READY_BOOT | protocol.READY_BUMPER)))
    replies = parser.feed(status + boot, 1.0)
    assert [(r.kind, r.value, r.last) for r in replies] == [
        ('ready', protocol.READY_BUMPER, 5),
        ('ready', protocol.READY_BOOT | protocol.READY_BUMPER, None)]
    assert parser.garbage_bytes == 0
    # flag sets the firmware never sends are line noise (0xFF above all), not statuses
    replies = parser.feed(bytes((0xFF, 0xF5, protocol.ready_byte(protocol.READY_REJECTED))), 2.0)
    assert [r.kind for r in replies] == ['garbage'] * 3


def test_reply_parser_reads_the_robot_id_of_an_idle_stamp():
    """Issue 19: a Stamp that holds no frame names its robot in place of the ACK."""
    parser = ReplyParser()
    boot_b = bytes((protocol.status_ack(protocol.idle_seq('b')),
                    protocol.ready_byte(protocol.READY_BOOT)))
    idle_a = bytes((protocol.status_ack(protocol.idle_seq('a')),
                    protocol.ready_byte(protocol.READY_MISSED)))
    holding = bytes((protocol.ack_byte(5), protocol.ready_byte()))
    old = bytes((protocol.ack_byte(protocol.NO_SEQ), protocol.ready_byte(protocol.READY_MISSED)))
    replies = parser.feed(boot_b + idle_a + holding + old, 1.0)
    assert [(r.value, r.last, r.robot) for r in replies] == [
        (protocol.READY_BOOT, None, 'b'), (protocol.READY_MISSED, None, 'a'), (0, 5, None),
        (protocol.READY_MISSED, protocol.NO_SEQ, None)]
    assert parser.garbage_bytes == 0
    # an id byte then garbage names nothing; an id byte beyond robot b is garbage
    replies = parser.feed(bytes((protocol.IDLE | 1, 0xD0, protocol.ready_byte(),
                                 protocol.IDLE | 2, protocol.ready_byte())), 2.0)
    assert [r.robot for r in replies if r.kind == 'ready'] == [None, None]


def test_reply_bytes_are_disjoint():
    ready = {protocol.ready_byte(f) for f in range(16)}
    acks = {protocol.ack_byte(s) for s in range(64)}
    idle = {protocol.status_ack(protocol.idle_seq(r)) for r in protocol.ROBOT_IDS}
    classes = [ready, acks, idle, {protocol.SYNC}, set(range(0x80))]
    assert sum(map(len, classes)) == len(set().union(*classes))
    assert protocol.ack_byte(protocol.NO_SEQ) not in {protocol.ack_byte(s) for s in range(63)}


def test_timing_budget_and_the_pulse_period_each_mode_keeps():
    """Item 5: Parallax's 0.25..0.33 ms an instruction, counted path by path, not 0.15 ms."""
    budget = protocol.exchange_budget(9600, 2)
    assert budget['byte_ms'] == pytest.approx(11 / 9.6)
    assert budget['instructions'] == 20   # status 2 + bumper 1 + listen 2 + accept 9 + pulse 6
    assert budget['instructions_ms'] == pytest.approx(20 * 0.33)
    assert budget['slack_ms'] > 5 and budget['pulse_period_ms'] == 25
    assert protocol.pulse_period(9600, 2) == protocol.pulse_period(9600, 1) == 0.025
    assert protocol.pulse_period(4800, 1) == 0.025
    slow = protocol.pulse_period(4800, 2)   # 4800 8N2 cannot keep 25 ms at the slow end
    assert slow > 0.025
    assert slow == pytest.approx(protocol.stamp_loop(4800, 2) + protocol.LINK_LATENCY_S,
                                 abs=1e-4)
    assert protocol.exchange_budget(4800, 2, protocol.STAMP_INSTRUCTION_FAST_S)['slack_ms'] > 0
    for baud in protocol.BAUD_RATES:
        for stop_bits in protocol.STOP_BITS:
            assert protocol.pulse_period(baud, stop_bits) >= 0.025
            assert protocol.missed_pulse(baud) > protocol.LISTEN_MS / 1000
    assert protocol.pulse_period(9600, 2, forward_pulse_us=2500) == 0.025
    for bad in (2400, 19200, '9600', 9600.0):
        with pytest.raises(ValueError, match='baud must be one of 4800, 9600'):
            protocol.check_baud(bad)
    for bad in (0, 3, 1.5, True):
        with pytest.raises(ValueError, match='stop_bits must be 1 or 2'):
            protocol.pulse_period(9600, bad)


def firmware_constants():
    constants = {}
    for name, value in re.findall(r'^(\w+)\s+(?:CON|PIN)\s+(\S+)', FIRMWARE.read_text(),
                                  re.M):
        if value.startswith('$'):
            constants[name] = int(value[1:], 16)
        elif value.startswith('%'):
            constants[name] = int(value[1:], 2)
        else:
            constants[name] = int(value)
    return constants


def test_firmware_matches_protocol_and_gait_table():
    fw = firmware_constants()
    assert fw['SyncByte'] == protocol.SYNC
    assert fw['ReadyByte'] == protocol.READY
    assert fw['FlagBoot'] == protocol.READY_BOOT and fw['FlagMissed'] == protocol.READY_MISSED
    assert fw['FlagRejected'] == protocol.READY_REJECTED
    assert fw['FlagBumper'] == protocol.READY_BUMPER
    assert fw['AckBase'] == protocol.ACK
    assert fw['NoSeq'] == protocol.NO_SEQ == protocol.SEQ_MODULO
    assert fw['DataMax'] == protocol.DATA_MAX
    assert (fw['CheckW1'], fw['CheckW2'], fw['CheckW3']) == protocol.CHECK_WEIGHTS
    assert fw['CheckOffset'] == protocol.CHECK_OFFSET
    assert fw['ListenMs'] == protocol.LISTEN_MS
    assert fw['LostLimit'] == protocol.LOST_LIMIT
    assert fw['Baud'] == protocol.BAUDMODES[9600]
    assert fw['StandStill'] == frames.load_gait_table().stand_still
    # PULSOUT units are 2 us: full back 1.0 ms, full forward 2.0 ms by default
    assert fw['BackUnits'] * 2 == protocol.BACK_PULSE_US == 1000
    assert fw['FwdUnits'] * 2 == protocol.FORWARD_PULSE_US == 2000
    assert fw['EdgeUnits'] == protocol.EDGE_UNITS
    assert fw['StandPins'] == fw['StandStill'] ^ fw['InvertMask']
    assert fw['BumperPin'] in (12, 13, 14) and fw['TimerPin'] == 15
    text = FIRMWARE.read_text()
    assert '{$PBASIC 2.5}' in text and '{$STAMP BS2}' in text
    # plain variables, no STR array: Parallax's advice for a sender that is not a Stamp
    assert ('SERIN SerialPin, Baud, ListenMs, Missed, [WAIT(SyncByte), seqIn, highIn, lowIn, '
            'checkIn]') in text


def firmware_statements():
    """The executable statements of the firmware, from Init on (labels and ENDIF are none)."""
    text = FIRMWARE.read_text()
    code = text[text.index('\nInit:'):]
    out = []
    for line in code.splitlines():
        line = line.split("'")[0].strip()
        if not line or re.fullmatch(r'\w+:', line) or line == 'ENDIF':
            continue
        out.append(line)
    return out


def test_every_firmware_statement_is_counted_once_in_the_timing_budget():
    """Item 5: protocol.FIRMWARE_PATHS counts the firmware's instructions, line by line."""
    statements = firmware_statements()
    listed = {text for path in protocol.FIRMWARE_PATHS.values() for text, _ in path}
    for text in listed:
        assert any(text in line for line in statements), f'{text!r} is not in the firmware'
    for line in statements:
        parts = [t for t in listed if t in line]
        assert parts, f'firmware statement {line!r} is not counted in FIRMWARE_PATHS'
    # the single-line IF with its assignment counts twice, as two instructions
    assert [t for t in listed if t in 'IF BumperPin = 0 THEN flags = flags | FlagBumper'] \
        and protocol.instructions('bumper_closed') == 1


def test_firmware_ram_fits_the_bs2():
    sizes = {'Bit': 1 / 8, 'Nib': 1 / 2, 'Byte': 1, 'Word': 2}
    total = 0.0
    for kind, _, count in re.findall(r'^\w+\s+VAR\s+(Bit|Nib|Byte|Word)(\((\d+)\))?',
                                     FIRMWARE.read_text(), re.M):
        total += sizes[kind] * (int(count) if count else 1)
    assert total <= 26, f'{total} bytes of RAM: the BS2 has 26'
    assert total == 8


def test_firmware_is_installed():
    from ament_index_python.packages import get_package_share_directory
    share = pathlib.Path(get_package_share_directory('servobot_bridge'))
    assert (share / 'firmware' / FIRMWARE.name).read_text() == FIRMWARE.read_text()
