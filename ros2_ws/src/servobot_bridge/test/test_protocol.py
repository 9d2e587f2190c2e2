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


def test_reply_bytes_are_disjoint():
    ready = {protocol.ready_byte(f) for f in range(8)}
    acks = {protocol.ack_byte(s) for s in range(64)}
    classes = [ready, acks, {protocol.SYNC}, set(range(0x80))]
    assert sum(map(len, classes)) == len(set().union(*classes))
    assert protocol.ack_byte(protocol.NO_SEQ) not in {protocol.ack_byte(s) for s in range(63)}


def test_byte_budget_fits_one_pulse():
    budget = protocol.exchange_budget(9600)
    assert budget['byte_ms'] == pytest.approx(1.0417, abs=1e-4)
    assert budget['stamp_to_pc_line_bytes'] == 7 and budget['total_line_bytes'] == 12
    for baud in protocol.BAUD_RATES:
        assert protocol.exchange_budget(baud)['slack_ms'] > 5
    assert protocol.exchange_budget(2400)['slack_ms'] < 0   # why 2400 is not allowed
    for bad in (2400, 19200, '9600', 9600.0):
        with pytest.raises(ValueError, match='baud must be one of 4800, 9600'):
            protocol.check_baud(bad)


def firmware_constants():
    constants = {}
    for name, value in re.findall(r'^(\w+)\s+CON\s+(\S+)', FIRMWARE.read_text(), re.M):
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
    assert fw['AckBase'] == protocol.ACK
    assert fw['NoSeq'] == protocol.NO_SEQ == protocol.SEQ_MODULO
    assert fw['DataMax'] == protocol.DATA_MAX
    assert (fw['CheckW1'], fw['CheckW2'], fw['CheckW3']) == protocol.CHECK_WEIGHTS
    assert fw['CheckOffset'] == protocol.CHECK_OFFSET
    assert fw['ListenMs'] == protocol.LISTEN_MS
    assert fw['LostLimit'] == protocol.LOST_LIMIT
    assert fw['Baud'] == protocol.BAUDMODES[9600]
    assert fw['StandStill'] == frames.load_gait_table().stand_still
    # PULSOUT units are 2 us: full back 1.0 ms, full forward 2.0 ms
    assert fw['BackUnits'] * 2 == 1000 and fw['FwdUnits'] * 2 == 2000
    text = FIRMWARE.read_text()
    assert '{$PBASIC 2.5}' in text and '{$STAMP BS2}' in text
    assert 'SERIN SerialPin, Baud, ListenMs, Missed, [WAIT(SyncByte), STR buf\\4]' in text


def test_firmware_is_installed():
    from ament_index_python.packages import get_package_share_directory
    share = pathlib.Path(get_package_share_directory('servobot_bridge'))
    assert (share / 'firmware' / FIRMWARE.name).read_text() == FIRMWARE.read_text()
