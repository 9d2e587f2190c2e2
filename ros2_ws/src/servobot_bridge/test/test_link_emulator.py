"""The Stamp emulator and the PC link over a real pty pair, without ROS.

The emulator behaves like the hardware: the firmware's instruction timing, bytes on the line at
the PC's baud and stop bits, a 1 ms USB adapter (16 ms where a test says so), DTR resetting the
Stamp at every open. Tests marked "item N" are issue 11's.
"""
import os
import select
import statistics
import subprocess
import sys
import termios
import time
import tty

import pytest

from servobot_bridge import link as link_module
from servobot_bridge import protocol
from servobot_bridge.commands import Commander
from servobot_bridge.emulator import StampEmulator
from servobot_bridge.frames import load_gait_table
from servobot_bridge.link import StampLink, diagnostic_level


@pytest.fixture(scope='module')
def table():
    return load_gait_table()


@pytest.fixture()
def emulator(tmp_path, table):
    emu = StampEmulator(link=str(tmp_path / 'stamp'), stand_still=table.stand_still,
                        log_path=str(tmp_path / 'stamp.jsonl'))
    emu.start()
    yield emu
    emu.stop()


class RawPc:
    """A bare client on the pty slave, to poke the emulated Stamp byte by byte (9600 8N2)."""

    def __init__(self, path, baud=termios.B9600, stop_bits=2):
        self.fd = os.open(path, os.O_RDWR | os.O_NOCTTY)
        tty.setraw(self.fd)
        attrs = termios.tcgetattr(self.fd)
        attrs[4] = attrs[5] = baud
        attrs[2] = attrs[2] | termios.CSTOPB if stop_bits == 2 else attrs[2] & ~termios.CSTOPB
        termios.tcsetattr(self.fd, termios.TCSANOW, attrs)

    def read(self, timeout):
        data = b''
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            ready, _, _ = select.select([self.fd], [], [], max(0, end - time.monotonic()))
            if ready:
                data += os.read(self.fd, 256)
        return data

    def wait_for(self, byte_test, timeout=1.0):
        """Read until a byte passing `byte_test` arrives; return the bytes read."""
        data = b''
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            ready, _, _ = select.select([self.fd], [], [], max(0, end - time.monotonic()))
            if ready:
                chunk = os.read(self.fd, 1)
                data += chunk
                if byte_test(chunk[0]):
                    return data
        raise AssertionError(f'nothing matching arrived; got {data.hex()}')

    def write(self, data):
        time.sleep(protocol.LISTEN_DELAY_S + 0.001)   # the Stamp gets from SEROUT into SERIN
        os.write(self.fd, data)

    def close(self):
        os.close(self.fd)


def is_ready(b):
    return b & ~protocol.READY_FLAGS == protocol.READY


def test_emulator_listens_after_ready_echoes_and_acks(tmp_path, table):
    # a wide listen window, so a slow test thread never lets it time out between steps
    emulator = StampEmulator(link=str(tmp_path / 'stamp'), stand_still=table.stand_still,
                             listen_ms=500).start()
    pc = RawPc(emulator.link)
    try:
        boot = pc.wait_for(is_ready)
        assert boot[-2:] == bytes((protocol.ack_byte(protocol.NO_SEQ),
                                   protocol.ready_byte(protocol.READY_BOOT)))
        frame = protocol.encode_frame(9, 0b001000000000)
        garbage = bytes((0x13, 0xD7, 0x00))   # 0xF0..0xFF are READY bytes now (bumper flag)
        pc.write(garbage + frame)   # WAIT(SYNC) skips the garbage
        status = pc.wait_for(is_ready)
        assert status.startswith(garbage + frame), 'the programming port echoes what it gets'
        assert status[-2:] == bytes((protocol.ack_byte(9), protocol.ready_byte()))
        assert emulator.wait_frames(1, 1.0)
        executed = emulator.frames[0]
        assert (executed.seq, executed.servos) == (9, 0b001000000000)
        assert executed.t_sync <= executed.t_done
        bad = bytearray(protocol.encode_frame(10, 0x123))
        bad[4] ^= 0x01
        pc.write(bytes(bad))
        status = pc.wait_for(is_ready)
        assert status[-2:] == bytes((protocol.ack_byte(9), protocol.ready_byte(
            protocol.READY_MISSED | protocol.READY_REJECTED)))
        pc.write(protocol.encode_frame(9, 0x0F0))   # a resend of seq 9 is not a new frame
        assert pc.wait_for(is_ready, timeout=3.0)[-2] == protocol.ack_byte(9)
        time.sleep(0.05)
        assert len(emulator.frames) == 1, 'neither the corrupted frame nor the resend ran'
        assert emulator.counts['rejected'] == 1 and emulator.counts['repeats'] == 1
        assert emulator.servos == 0b001000000000, 'the Stamp holds the last good activation'
    finally:
        pc.close()
        emulator.stop()


def test_bytes_outside_the_listen_window_are_lost(tmp_path, table):
    # a long servo phase makes the Stamp's deaf time wide enough to hit deterministically
    emu = StampEmulator(link=str(tmp_path / 'stamp'), stand_still=table.stand_still,
                        pulse_phase=0.4)
    emu.start()
    pc = RawPc(emu.link)
    try:
        pc.wait_for(is_ready)
        deadline = time.monotonic() + 5.0
        while emu.counts['timeouts'] == 0 and time.monotonic() < deadline:
            time.sleep(0.002)   # until its SERIN has timed out: it is pulsing for 0.4 s
        pc.write(protocol.encode_frame(1, 0x0F0))
        status = pc.wait_for(is_ready)
        assert status[-1] & protocol.READY_MISSED
        assert status[-2] == protocol.ack_byte(protocol.NO_SEQ)
        pc.write(protocol.encode_frame(2, 0x00F))
        assert pc.wait_for(is_ready)[-2] == protocol.ack_byte(2)
        assert emu.wait_frames(1, 1.0)
        assert [(f.seq, f.servos) for f in emu.frames] == [(2, 0x00F)]
        assert emu.counts['lost_bytes'] == protocol.FRAME_BYTES
    finally:
        pc.close()
        emu.stop()


def test_emulator_stands_still_when_the_link_goes_quiet(emulator, table):
    pc = RawPc(emulator.link)
    try:
        pc.wait_for(is_ready)
        pc.write(protocol.encode_frame(0, 0b110000111100))
        assert emulator.wait_frames(1, 1.0)
        assert emulator.servos == 0b110000111100
        deadline = time.monotonic() + 2.0
        while emulator.servos != table.stand_still and time.monotonic() < deadline:
            pc.read(0.05)
        assert emulator.servos == table.stand_still
        assert emulator.counts['stand_stills'] == 1
    finally:
        pc.close()


def run_link(emulator, table, commander, events=None):
    sent = []
    link = StampLink(emulator.link, 9600, commander.next_frame, table.stand_still,
                     on_frame=lambda frame, t: sent.append(frame),
                     on_event=lambda level, msg: events.append(msg) if events is not None
                     else None)
    link.start()
    return link, sent


def servos_of(emulator, start=0):
    return [f.servos for f in emulator.frames[start:]]


@pytest.mark.slow
def test_link_delivers_a_gait_frame_for_frame(emulator, table):
    commander = Commander(table)
    commander.run_gait(23, 3, time.monotonic())
    link, sent = run_link(emulator, table, commander)
    try:
        assert emulator.wait_frames(29 * 3 + 10, 10.0)
    finally:
        link.stop()
    executed = servos_of(emulator)
    expected = list(table.cycle(23)) * 3
    assert executed[:87] == expected
    assert set(executed[87:]) == {table.stand_still}
    assert [f.servos for f in sent[:87]] == expected, 'published = executed'
    stats = link.stats()
    assert stats['frames_sent'] == len(sent)
    # every byte the Stamp missed belongs to a frame the link noticed and sent again
    assert emulator.counts['lost_bytes'] <= stats['retries'] * protocol.FRAME_BYTES
    assert stats['link_state'] == 'stopped'
    assert executed[-1] == table.stand_still


def test_stop_sends_a_stand_still_frame(emulator, table):
    commander = Commander(table)
    commander.run_gait(16, 31, time.monotonic())
    link, _ = run_link(emulator, table, commander)
    swing = table.cycle(16)[2]    # pulses 2..11: far from the cycle's rest pose
    assert emulator.wait_frames(35, 30.0)
    deadline = time.monotonic() + 5.0
    while emulator.frames[-1].servos != swing and time.monotonic() < deadline:
        time.sleep(0.002)
    link.stop()
    # stop() has written the frame; the emulated Stamp's thread may not have read it yet:
    # wait until no frame has come for 0.3 s (12 pulses)
    deadline, count, since = time.monotonic() + 10.0, -1, time.monotonic()
    while time.monotonic() < deadline and time.monotonic() - since < 0.3:
        if len(emulator.frames) != count:
            count, since = len(emulator.frames), time.monotonic()
        time.sleep(0.002)
    n = len(emulator.frames)
    servos = servos_of(emulator)
    walk = (list(table.cycle(16)) * 31)[:n]
    assert servos[:-1] == walk[:-1], 'it was walking until stop()'
    # the last frame stands; where the walk's own next frame would not have, it is stop()'s
    assert servos[-1] == table.stand_still and link.final_stand_still_sent
    time.sleep(0.1)
    assert len(emulator.frames) == n, 'nothing is sent after stop()'


@pytest.mark.slow
def test_a_late_frame_does_not_leave_the_link_a_status_behind(emulator, table):
    """One stall of the PC past the Stamp's window: one slow pulse, then full rate again."""
    commander = Commander(table)
    commander.run_gait(16, 31, time.monotonic())
    link, _ = run_link(emulator, table, commander)
    sleep_until, calls = link._sleep_until, [0]

    def stall_once(deadline):
        calls[0] += 1
        if calls[0] == 30:
            time.sleep(protocol.LISTEN_MS / 1000 + 0.02)   # the frame lands a window late
        sleep_until(deadline)
    link._sleep_until = stall_once
    try:
        assert emulator.wait_frames(150, 10.0)
    finally:
        link.stop()
    executed = servos_of(emulator)[:150]
    assert executed == (list(table.cycle(16)) * 31)[:150], 'once each, in order'
    periods = [b.t_sync - a.t_sync for a, b in zip(emulator.frames[60:149],
                                                    emulator.frames[61:150])]
    slow = [p for p in periods if p > 1.5 * protocol.PULSE_PERIOD]
    # a link left one status behind makes every pulse two long; a busy host only a few
    assert len(slow) < len(periods) / 3, f'{len(slow)} of {len(periods)} pulses were slow'


@pytest.mark.slow
def test_link_survives_garbage_on_both_lines(emulator, table):
    commander = Commander(table)
    commander.run_gait(9, 4, time.monotonic())
    # a second writer on the PC side of the line, opened first: an open resets the Stamp (DTR)
    noise = RawPc(emulator.slave_path)
    link, _ = run_link(emulator, table, commander)
    try:
        assert emulator.wait_frames(10, 30.0)
        for _ in range(5):
            emulator.send_to_pc(bytes((0xD5, 0xFF, 0xC7, protocol.ack_byte(63), 0xE0)))
            noise.write(bytes((protocol.SYNC, 0x01, 0xFF, 0x7E, 0x00, 0x42)))
            time.sleep(0.1)
        assert emulator.wait_frames(29 * 4 + 5, 10.0)
    finally:
        noise.close()
        link.stop()
    stats = link.stats()
    assert stats['garbage_bytes'] >= 5 * 4
    # garbage never becomes an executed frame: the walk is intact, pulse for pulse
    expected = list(table.cycle(9)) * 4
    executed = [s for s in servos_of(emulator) if s != table.stand_still]
    assert executed == [s for s in expected if s != table.stand_still]


@pytest.mark.slow
def test_unplug_and_replug_recovers_within_2_s(emulator, table):
    commander = Commander(table)
    commander.run_gait(16, 31, time.monotonic())
    events = []
    link, _ = run_link(emulator, table, commander, events)
    try:
        assert emulator.wait_frames(20, 5.0)
        emulator.unplug()
        assert not os.path.exists(emulator.link)
        before = len(emulator.frames)
        time.sleep(0.6)
        assert link.stats()['link_state'] == 'disconnected'
        t_replug = time.monotonic()
        emulator.replug()
        assert emulator.wait_frames(before + 40, 5.0), 'frames continue after the replug'
    finally:
        link.stop()
    first_after = emulator.frames[before]
    assert first_after.t_sync - t_replug < 2.0
    stats = link.stats()
    assert stats['reconnects'] == 1
    assert any('serial link lost' in m for m in events)
    assert any('link up' in m for m in events[events.index('link disconnected (%s)'
                                                            % emulator.link):])
    # the walk carries on where it stopped (the frame in flight at the unplug may repeat)
    walk = list(table.cycle(16)) * 31
    executed = servos_of(emulator)[:before + 40]
    resumed = executed[before:]
    assert executed[:before] == walk[:before]
    assert resumed in (walk[before:before + 40], walk[before - 1:before + 39])


def test_a_failing_callback_does_not_stop_the_clock(emulator, table, capfd):
    def broken(*args):
        raise RuntimeError('subscriber gone')
    link = StampLink(emulator.link, 9600, Commander(table).next_frame, table.stand_still,
                     on_frame=broken, on_event=broken)
    link.start()
    try:
        assert emulator.wait_frames(20, 5.0)
    finally:
        link.stop()
    assert link.stats()['frames_sent'] >= 20
    assert 'callback broken failed' in capfd.readouterr().err


def test_missing_port_is_retried_not_fatal(tmp_path, table):
    events = []
    link = StampLink(str(tmp_path / 'nothing-here'), 9600, Commander(table).next_frame,
                     table.stand_still, on_event=lambda level, msg: events.append(msg),
                     backoff_max=0.1)
    link.start()
    time.sleep(0.5)
    link.stop()
    assert link.stats()['link_state'] == 'stopped'
    cannot_open = [m for m in events if 'cannot open' in m]
    assert len(cannot_open) == 1, 'one log line per outage, not one per retry'


def test_a_second_link_never_opens_a_port_in_use(emulator, table):
    """Item 6: every open resets the Stamp (DTR), so a second bridge must not even try."""
    commander = Commander(table)
    commander.run_gait(16, 31, time.monotonic())
    link, _ = run_link(emulator, table, commander)
    try:
        assert emulator.wait_frames(20, 5.0)
        opens, resets = emulator.counts['pc_opens'], emulator.counts['dtr_resets']
        events = []
        second = StampLink(emulator.link, 9600, Commander(table).next_frame, table.stand_still,
                           on_event=lambda level, msg: events.append(msg), backoff_max=0.1)
        second.start()
        time.sleep(0.6)   # several retries
        state = second.stats()['link_state']
        second.stop()
        assert emulator.counts['pc_opens'] == opens, 'the second link never opened the port'
        assert emulator.counts['dtr_resets'] == resets, 'so the Stamp was never reset'
        assert state == 'busy' and second.stats()['frames_sent'] == 0
        assert any('is in use (locked by pid' in m for m in events)
        n = len(emulator.frames)
        assert emulator.wait_frames(n + 20, 5.0)
    finally:
        link.stop()
    assert servos_of(emulator)[:n + 20] == (list(table.cycle(16)) * 31)[:n + 20]


def test_emulator_cli_help_and_bad_args():
    run = [sys.executable, '-m', 'servobot_bridge.emulator']
    out = subprocess.run(run + ['--help'], capture_output=True, text=True, timeout=30)
    assert out.returncode == 0 and '--link' in out.stdout
    out = subprocess.run(run + ['--baud', '2400'], capture_output=True, text=True, timeout=30)
    assert out.returncode == 2
    assert out.stderr.strip().count('\n') == 0 and 'baud must be one of' in out.stderr


def test_emulator_cli_runs_and_logs(tmp_path, table):
    import json
    link = tmp_path / 'stamp'
    log = tmp_path / 'log.jsonl'
    proc = subprocess.Popen([sys.executable, '-m', 'servobot_bridge.emulator', '--link',
                             str(link), '--log', str(log), '--frames', '30'],
                            stdout=subprocess.PIPE, text=True)
    try:
        line = proc.stdout.readline()
        assert 'stamp_bridge --port' in line and str(link) in line
        commander = Commander(table)
        commander.run_gait(16, 1, time.monotonic())
        sent = []
        pc = StampLink(str(link), 9600, commander.next_frame, table.stand_still,
                       on_frame=lambda frame, t: sent.append(frame))
        pc.start()
        assert proc.wait(timeout=10) == 0
        pc.stop()
        records = [json.loads(x) for x in log.read_text().splitlines()]
        executed = [r for r in records if r['event'] == 'frame']
        assert len(executed) >= 30
        assert [r['servos'] for r in executed[:29]] == list(table.cycle(16))
        assert all(a['t_sync'] < b['t_sync'] for a, b in zip(executed, executed[1:]))
        assert executed[0]['bits'] == format(table.cycle(16)[0], '012b')
    finally:
        if proc.poll() is None:
            proc.kill()
        proc.stdout.close()


# --- issue 11: what the hardware does ------------------------------------------------------

def walk_of(table, gait=16, cycles=31):
    return list(table.cycle(gait)) * cycles


def assert_once_in_order(executed, walk, repeats_allowed=0):
    """Executed = the walk, except that up to `repeats_allowed` frames ran twice in a row."""
    i = repeats = 0
    for k, servos in enumerate(executed):
        if servos == walk[i]:
            i += 1
        elif i and servos == walk[i - 1] and executed[k - 1] == walk[i - 1]:
            repeats += 1   # the frame in flight at a reset, once more
        else:
            raise AssertionError(f'frame {k}: {servos} is neither walk[{i}] nor a repeat')
    assert repeats <= repeats_allowed, f'{repeats} frames ran twice'


def test_a_bouncing_adapter_does_not_kill_the_link_thread(emulator, table):
    """Item 1: termios.error from pyserial's open (unwrapped tcflush) is a serial error."""
    emulator.bounce(times=2, down=0.05)
    commander = Commander(table)
    commander.run_gait(16, 31, time.monotonic())
    events = []
    link, _ = run_link(emulator, table, commander, events)
    try:
        assert emulator.wait_frames(40, 10.0), f'no frames after the bounces: {events}'
        assert link.stats()['link_state'] == 'up'
    finally:
        link.stop()
    assert emulator.counts['bounces'] == 2
    assert any('termios' in m and 'errno 5' in m for m in events), events
    assert link.stats()['faults'] == 0
    assert servos_of(emulator)[:40] == walk_of(table)[:40]


def test_an_unexpected_exception_is_a_fault_reported_and_the_thread_restarts(emulator, table):
    """Item 1: any other exception in the link thread: ERROR, restart with backoff, not silent."""
    commander = Commander(table)
    commander.run_gait(16, 31, time.monotonic())
    calls = [0]

    def next_frame(now):
        calls[0] += 1
        if calls[0] == 15:
            raise RuntimeError('a bug in the frame source')
        return commander.next_frame(now)
    events = []
    link = StampLink(emulator.link, 9600, next_frame, table.stand_still,
                     on_event=lambda level, msg: events.append((level, msg)))
    link.start()
    try:
        deadline = time.monotonic() + 5
        while calls[0] < 15 and time.monotonic() < deadline:
            time.sleep(0.005)
        n = len(emulator.frames)
        assert emulator.wait_frames(n + 30, 5.0), \
            f'no frames after the exception; link_state {link.stats()["link_state"]!r}'
        stats = link.stats()   # within 5 s of the fault: still an ERROR
        assert link.alive and stats['link_state'] == 'up'
        assert stats['faults'] == 1
        assert diagnostic_level(stats, link.alive)[0] == 'error'
        assert 'RuntimeError: a bug in the frame source' in diagnostic_level(stats)[1]
    finally:
        link.stop()
    assert ('error', next(m for lv, m in events if 'link thread fault' in m)) in events
    assert servos_of(emulator)[:n + 30] == walk_of(table)[:n + 30], 'nothing lost or repeated'


def test_diagnostics_never_read_ok_for_a_dead_thread():
    stats = {'link_state': 'up', 'last_error': '', 'last_error_age': -1.0, 'last_fault_age': -1.0}
    assert diagnostic_level(stats, alive=True) == ('ok', 'up')
    assert diagnostic_level(stats, alive=False)[0] == 'error'
    assert diagnostic_level(dict(stats, link_state='busy'))[0] == 'error'


def test_the_link_sends_8n2_and_keeps_the_period_4800_baud_really_has(tmp_path, table):
    """Items 4 and 5: 2 stop bits and 4800 baud first-class; 4800 8N2 keeps 25.7 ms, not 25."""
    emu = StampEmulator(link=str(tmp_path / 'stamp'), baud=4800, stand_still=table.stand_still)
    emu.start()
    commander = Commander(table, period=protocol.pulse_period(4800, 2))
    commander.run_gait(16, 31, time.monotonic())
    link = StampLink(emu.link, 4800, commander.next_frame, table.stand_still, stop_bits=2)
    link.start()
    try:
        assert emu.wait_frames(80, 10.0)
    finally:
        link.stop()
        emu.stop()
    assert emu.pc_line == (4800, 2), 'the Stamp saw the PC send 4800 8N2'
    assert link.period == protocol.pulse_period(4800, 2) > protocol.PULSE_PERIOD
    assert servos_of(emu)[:80] == walk_of(table)[:80]
    periods = [b.t_sync - a.t_sync for a, b in zip(emu.frames[20:79], emu.frames[21:80])]
    # no pulse is shorter than the Stamp's own loop at 4800 8N2 (a lower bound: load only adds)
    assert min(periods) >= protocol.stamp_loop(4800, 2, bumper_closed=False) - 0.001


def test_a_pc_at_another_baud_gets_garbage_and_drives_nothing(tmp_path, table):
    emu = StampEmulator(link=str(tmp_path / 'stamp'), baud=4800, stand_still=table.stand_still)
    emu.start()
    commander = Commander(table)
    commander.run_gait(16, 31, time.monotonic())
    link = StampLink(emu.link, 9600, commander.next_frame, table.stand_still)
    link.start()
    try:
        time.sleep(1.0)
        stats = link.stats()
    finally:
        link.stop()
        emu.stop()
    assert emu.frames == [] and emu.counts['garbled_bytes'] > 0
    assert stats['garbage_bytes'] > 0 and stats['link_state'] == 'stamp_silent'


def test_the_emulator_keeps_the_firmware_instruction_timing(tmp_path, table):
    """Item 5: a PC that answers every status at once cannot pulse faster than the firmware."""
    emu = StampEmulator(link=str(tmp_path / 'stamp'), stand_still=table.stand_still,
                        adapter_latency=0.0)
    emu.start()
    pc = RawPc(emu.link)
    try:
        pc.wait_for(is_ready)
        # a loaded host may delay this thread past a window (the frame is then missed, not
        # executed): write on until 40 frames ran, and time only frames that followed each other
        seq = 0
        while len(emu.frames) < 40 and seq < 400:
            pc.write(protocol.encode_frame(seq % 60, 0x0F0 + seq % 0x100))
            pc.wait_for(is_ready)
            seq += 1
        assert emu.wait_frames(40, 1.0)
    finally:
        pc.close()
        emu.stop()
    periods = [b.t_sync - a.t_sync for a, b in zip(emu.frames[5:39], emu.frames[6:40])
               if (b.seq - a.seq) % 60 == 1]
    assert len(periods) >= 10, 'most frames followed each other'
    loop = protocol.stamp_loop(9600, 2, bumper_closed=False)
    assert loop > 0.015   # 20 instructions at 0.33 ms, the servo pulse, 7 bytes on the line
    assert min(periods) >= loop - 0.0005
    # and it is not slower than the firmware by much: a loaded host's thread wake-ups only add
    assert statistics.median(periods) < loop + protocol.LISTEN_DELAY_S + 0.02


def test_every_open_resets_the_stamp_and_only_the_frame_in_flight_repeats(emulator, table):
    """Item 6: DTR at each open, resets while the port is open: no frame skipped or repeated
    but the one in flight, and the walk keeps its place."""
    commander = Commander(table)
    commander.run_gait(16, 31, time.monotonic())
    events = []
    link, _ = run_link(emulator, table, commander, events)
    try:
        assert emulator.wait_frames(15, 5.0)
        assert emulator.counts['dtr_resets'] == 1, 'the open reset the Stamp'
        for _ in range(3):
            emulator.reset()                      # a glitch with the port open
            assert emulator.wait_frames(len(emulator.frames) + 12, 5.0)
        emulator.unplug()
        time.sleep(0.3)
        emulator.replug()                         # the reopen raises DTR again
        assert emulator.wait_frames(len(emulator.frames) + 30, 5.0)
    finally:
        link.stop()
    assert emulator.counts['dtr_resets'] == 2 and emulator.counts['boots'] >= 6
    executed = [s for s in servos_of(emulator)[:-1]]
    assert_once_in_order(executed, walk_of(table), repeats_allowed=4)
    assert any('reset by opening the port (DTR), as expected' in m for m in events)
    assert sum('restarted while the port was open' in m for m in events) >= 1


def test_the_cable_without_dtr_never_resets(tmp_path, table):
    emu = StampEmulator(link=str(tmp_path / 'stamp'), stand_still=table.stand_still,
                        dtr_reset=False).start()
    commander = Commander(table)
    link = StampLink(emu.link, 9600, commander.next_frame, table.stand_still)
    link.start()
    try:
        assert emu.wait_frames(10, 30.0)
    finally:
        link.stop()
        emu.stop()
    assert emu.counts['dtr_resets'] == 0 and emu.counts['boots'] == 1


def test_a_failed_low_latency_setting_is_reported(emulator, table, monkeypatch):
    """Item 7: on a USB adapter (a pty here, taken for one) the failure is logged and in stats."""
    monkeypatch.setattr(link_module, 'is_pty', lambda port: False)
    events = []
    link, _ = run_link(emulator, table, Commander(table), events)
    try:
        assert emulator.wait_frames(10, 30.0)
        stats = link.stats()
    finally:
        link.stop()
    assert any('could not set low-latency mode' in m for m in events), events
    assert stats['low_latency'].startswith('failed') and '16 ms' in stats['low_latency']
    stats.update(last_error_age=-1.0)
    assert diagnostic_level(stats)[0] == 'warn'
    assert link.latency == protocol.FTDI_DEFAULT_LATENCY_S


@pytest.mark.slow
def test_with_a_16ms_adapter_the_link_degrades_as_the_readme_says(tmp_path, table, monkeypatch):
    """Item 7: FTDI's default latency: every frame once, in order, no window missed; pulses
    stretch when a status waits in the adapter (README, "USB latency")."""
    monkeypatch.setattr(link_module, 'is_pty', lambda port: False)
    emu = StampEmulator(link=str(tmp_path / 'stamp'), stand_still=table.stand_still,
                        adapter_latency=0.016).start()
    commander = Commander(table)
    commander.run_gait(16, 31, time.monotonic())
    link = StampLink(emu.link, 9600, commander.next_frame, table.stand_still)
    link.start()
    try:
        assert emu.wait_frames(200, 15.0)
    finally:
        link.stop()
        emu.stop()
    stats = link.stats()
    assert servos_of(emu)[:200] == walk_of(table)[:200]
    # by design none; a loaded host that starves the emulated Stamp's thread (it shares this
    # process) makes it count a few windows missed: at most 1 in 20
    assert stats['missed'] <= 10, 'the link does not send into closed windows'
    assert stats['late_frames'] > 0, 'statuses wait for the adapter: some frames go late'
    periods = [b.t_sync - a.t_sync for a, b in zip(emu.frames[20:199], emu.frames[21:200])]
    assert statistics.median(periods) > protocol.PULSE_PERIOD   # a lower bound: load only adds
