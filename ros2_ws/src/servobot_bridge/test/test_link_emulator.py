"""The Stamp emulator and the PC link over a real pty pair, without ROS.

The emulator behaves like the hardware: the firmware's instruction timing, bytes on the line at
the PC's baud and stop bits, a 1 ms USB adapter (16 ms where a test says so), DTR resetting the
Stamp at every open. Each emulated Stamp runs in a process of its own (the `stamp` fixture,
servobot_testing.stamp), as a real Stamp is its own machine: what this process does (the link
under test, the test's own waiting) cannot delay it. So the bounds here are the design's, not a
loaded host's. Tests marked "item N" are issue 11's.
"""
import errno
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
from servobot_bridge.emulator import BouncingOpen
from servobot_bridge.frames import load_gait_table
from servobot_bridge.link import RetryLog, StampLink, diagnostic_level
from servobot_testing.cli import assert_one_line_error
from servobot_testing.waiting import wait_until


@pytest.fixture(scope='module')
def table():
    return load_gait_table()


@pytest.fixture()
def emulator(stamp):
    return stamp()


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


def test_emulator_listens_after_ready_echoes_and_acks(stamp, table):
    # a wide listen window, so this test's steps never let it time out between them
    emulator = stamp(listen_ms=500)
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
        # the Stamp's own count of the resend it did not run (as of the pulse before that
        # status): a frame it ran would be in its record before it
        emulator.wait(lambda: emulator.counts['repeats'] == 1, 5.0, 'the resend counted')
        assert len(emulator.frames) == 1, 'neither the corrupted frame nor the resend ran'
        assert emulator.counts['rejected'] == 1
        assert emulator.servos == 0b001000000000, 'the Stamp holds the last good activation'
    finally:
        pc.close()


def test_bytes_outside_the_listen_window_are_lost(stamp, table):
    # a long servo phase makes the Stamp's deaf time wide enough to hit deterministically
    emu = stamp(pulse_phase=0.4)
    pc = RawPc(emu.link)
    try:
        pc.wait_for(is_ready)
        # until its SERIN has timed out: then it is pulsing for 0.4 s
        emu.wait(lambda: emu.counts['timeouts'] > 0, 5.0, 'a listen window to time out')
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


def test_emulator_stands_still_when_the_link_goes_quiet(emulator, table):
    pc = RawPc(emulator.link)
    try:
        pc.wait_for(is_ready)
        pc.write(protocol.encode_frame(0, 0b110000111100))
        assert emulator.wait_frames(1, 1.0)

        def since_the_frame():
            return [p.servos for p in emulator.pulses if p.t > emulator.frames[0].t_done]
        emulator.wait(lambda: table.stand_still in since_the_frame(), 2.0,
                      'the Stamp to stand still on its own')
        assert emulator.counts['stand_stills'] == 1
        # exactly as the firmware says: the frame's pulse and LOST_LIMIT - 1 windows missed
        # hold the activation, the LOST_LIMIT-th stands
        held = since_the_frame()
        assert held[:protocol.LOST_LIMIT] == [0b110000111100] * protocol.LOST_LIMIT
        assert held[protocol.LOST_LIMIT] == table.stand_still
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
    emulator.wait(lambda: emulator.frames[-1].servos == swing, 5.0, 'a swing frame')
    link.stop()
    # stop() returns once the Stamp acknowledged the stand-still, which it does in the status
    # after it ran it: the frame itself, awaited in the Stamp's record
    assert link.final_stand_still_sent, 'the Stamp acknowledged the stand-still frame'
    emulator.wait(lambda: emulator.frames[-1].servos == table.stand_still, 5.0,
                  "stop()'s stand-still frame")
    n = len(emulator.frames)
    servos = servos_of(emulator)
    walk = (list(table.cycle(16)) * 31)[:n]
    assert servos[:-1] == walk[:-1], 'it was walking until stop()'
    # nothing after stop(): the port is closed, so the Stamp's next windows all time out; 12 of
    # them (its own count) hold no frame, and by the 8th it stands on its own anyway
    timeouts = emulator.counts['timeouts']
    emulator.wait(lambda: emulator.counts['timeouts'] >= timeouts + 12, 5.0,
                  '12 listen windows after stop()')
    assert len(emulator.frames) == n, 'nothing is sent after stop()'


def test_stop_stands_still_even_when_the_link_thread_was_held_up(emulator, table):
    """A host that holds the link thread up past the stand-still's time budget (GIL, load)
    must not cost it its tries: the READYs that came meanwhile wait in the port for it."""
    commander = Commander(table)
    commander.run_gait(16, 31, time.monotonic())
    offset, in_final = [0.0], [False]
    link = StampLink(emulator.link, 9600, commander.next_frame, table.stand_still,
                     clock=lambda: time.monotonic() + offset[0])
    final, take_ready = link._final_stand_still, link._take_ready

    def final_stand_still():
        in_final[0] = True
        final()

    def held_up_once(timeout):
        if in_final[0] and not offset[0]:
            offset[0] = 1.0   # the thread runs again 1 s later than it meant to: its clock says
        return take_ready(timeout)
    link._final_stand_still, link._take_ready = final_stand_still, held_up_once
    link.start()
    assert emulator.wait_frames(20, 30.0)
    link.stop()
    assert offset[0] == 1.0, 'the hold-up happened in the final stand-still'
    assert link.final_stand_still_sent, 'the held-up link gave up without trying'
    emulator.wait(lambda: emulator.frames[-1].servos == table.stand_still, 5.0,
                  "stop()'s stand-still frame")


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
    # a link left one status behind makes every pulse two long: after the one stall, none is
    assert slow == [], f'{len(slow)} of {len(periods)} pulses were slow: {slow}'


@pytest.mark.slow
def test_link_survives_garbage_on_both_lines(emulator, table):
    commander = Commander(table)
    commander.run_gait(9, 4, time.monotonic())
    # a second writer on the PC side of the line, opened first: an open resets the Stamp (DTR)
    noise = RawPc(emulator.slave_path)
    events = []
    link, _ = run_link(emulator, table, commander, events)
    try:
        assert emulator.wait_frames(10, 30.0)
        for _ in range(5):   # noise every 4 pulses of the Stamp
            emulator.send_to_pc(bytes((0xD5, 0xFF, 0xC7, protocol.ack_byte(63), 0xE0)))
            noise.write(bytes((protocol.SYNC, 0x01, 0xFF, 0x7E, 0x00, 0x42)))
            emulator.wait_pulses(4)
        assert emulator.wait_frames(29 * 4 + 5, 10.0)
    finally:
        noise.close()
        link.stop()
    stats = link.stats()
    assert stats['garbage_bytes'] >= 5 * 4
    # each re-send is counted, and only the first of the spell is a line of its own
    resends = [e for e in events if 'sending again' in e or 'sending it again' in e]
    assert len(resends) == min(stats['retries'], 1), (stats['retries'], events)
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
        wait_until(lambda: link.stats()['link_state'] == 'disconnected', 5.0,
                   'the link to see the unplug')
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


def tries_counted(link, method='_open'):
    """Count the link's calls of `method` (each a try to open the port)."""
    calls = []
    real = getattr(link, method)

    def counted(*args):
        calls.append(time.monotonic())
        return real(*args)
    setattr(link, method, counted)
    return calls


def test_missing_port_is_retried_not_fatal(tmp_path, table):
    events = []
    link = StampLink(str(tmp_path / 'nothing-here'), 9600, Commander(table).next_frame,
                     table.stand_still, on_event=lambda level, msg: events.append(msg),
                     backoff_max=0.1)
    opens = tries_counted(link)
    link.start()
    wait_until(lambda: len(opens) >= 4, 10.0, 'four tries to open the port')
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
        tries = tries_counted(second, '_lock_port')
        second.start()
        wait_until(lambda: len(tries) >= 4, 10.0, "four of the second link's tries")
        state = second.stats()['link_state']
        second.stop()
        emulator.wait_pulses(2)   # an open would be in the Stamp's counts by its next pulse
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
    assert_one_line_error(out, 'baud must be one of')
    for args, words in ((['--control'], '--control needs --record'),
                        (['--listen-ms', '0'], '--listen-ms = 0 is out of range 1..1000'),
                        (['--pulse-phase', '9'], '--pulse-phase = 9 is out of range 0..5 s')):
        out = subprocess.run(run + args, capture_output=True, text=True, timeout=30)
        assert_one_line_error(out, words, ' '.join(args))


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


def test_a_bouncing_open_fails_the_flush_of_that_port_only_and_as_often_as_armed():
    """emulator.BouncingOpen, the PC's side of a bounce (the stamp helper's and the in-process
    emulator's): tcflush of that pty raises EIO `times` times, then termios is as it was."""
    real = termios.tcflush
    master, slave = os.openpty()
    other_master, other = os.openpty()
    bounced = []
    try:
        bouncer = BouncingOpen(lambda: os.ttyname(slave), lambda: bounced.append(1))
        bouncer.arm(2)
        termios.tcflush(other, termios.TCIFLUSH)   # another port: untouched
        for _ in range(2):
            with pytest.raises(termios.error) as raised:
                termios.tcflush(slave, termios.TCIFLUSH)
            assert raised.value.args[0] == errno.EIO
        assert bounced == [1, 1] and termios.tcflush is real, 'disarmed after the last'
        termios.tcflush(slave, termios.TCIFLUSH)
    finally:
        termios.tcflush = real
        for fd in (master, slave, other_master, other):
            os.close(fd)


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
        wait_until(lambda: calls[0] >= 15, 5.0, 'the faulty 15th frame')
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


def test_the_link_sends_8n2_and_keeps_the_period_4800_baud_really_has(stamp, table):
    """Items 4 and 5: 2 stop bits and 4800 baud first-class; 4800 8N2 keeps 25.7 ms, not 25."""
    emu = stamp(baud=4800)
    commander = Commander(table, period=protocol.pulse_period(4800, 2))
    commander.run_gait(16, 31, time.monotonic())
    link = StampLink(emu.link, 4800, commander.next_frame, table.stand_still, stop_bits=2)
    link.start()
    try:
        assert emu.wait_frames(80, 10.0)
    finally:
        link.stop()
    assert emu.pc_line == (4800, 2), 'the Stamp saw the PC send 4800 8N2'
    assert link.period == protocol.pulse_period(4800, 2) > protocol.PULSE_PERIOD
    assert servos_of(emu)[:80] == walk_of(table)[:80]
    periods = [b.t_sync - a.t_sync for a, b in zip(emu.frames[20:79], emu.frames[21:80])]
    # no pulse is shorter than the Stamp's own loop at 4800 8N2 (a lower bound: a late PC
    # only lengthens one)
    assert min(periods) >= protocol.stamp_loop(4800, 2, bumper_closed=False) - 0.001


def test_a_pc_at_another_baud_gets_garbage_and_drives_nothing(stamp, table):
    emu = stamp(baud=4800)
    commander = Commander(table)
    commander.run_gait(16, 31, time.monotonic())
    link = StampLink(emu.link, 9600, commander.next_frame, table.stand_still)
    link.start()
    try:
        # the link's own verdict: READY_TIMEOUT without a READY it could read
        wait_until(lambda: link.stats()['link_state'] == 'stamp_silent'
                   and link.stats()['garbage_bytes'] > 0, 10.0, 'the link to call it silent')
        # a link that never read a READY never sends a frame (it waits for the Stamp to lead)
        assert link.stats()['frames_sent'] == 0
        # ...and what it sends anyway is garbled on the Stamp's side; 20 of its pulses more
        emu.wait_pulses(20)
        stats = link.stats()
    finally:
        link.stop()
    assert emu.frames == [] and emu.counts['garbled_bytes'] > 0
    assert stats['garbage_bytes'] > 0 and stats['link_state'] == 'stamp_silent'


def test_the_emulator_keeps_the_firmware_instruction_timing(stamp, table):
    """Item 5: a PC that answers every status at once cannot pulse faster than the firmware."""
    emu = stamp(adapter_latency=0.0)
    pc = RawPc(emu.link)
    try:
        pc.wait_for(is_ready)
        # this test is the PC: should the host delay it past a window, the frame is missed, not
        # executed; so write on until 40 frames ran, and time only frames that followed each other
        seq = 0
        while len(emu.frames) < 40 and seq < 400:
            pc.write(protocol.encode_frame(seq % 60, 0x0F0 + seq % 0x100))
            pc.wait_for(is_ready)
            seq += 1
        assert emu.wait_frames(40, 1.0)
    finally:
        pc.close()
    periods = [b.t_sync - a.t_sync for a, b in zip(emu.frames[5:39], emu.frames[6:40])
               if (b.seq - a.seq) % 60 == 1]
    assert len(periods) >= 30, 'most frames followed each other'
    loop = protocol.stamp_loop(9600, 2, bumper_closed=False)
    assert loop > 0.015   # 20 instructions at 0.33 ms, the servo pulse, 7 bytes on the line
    assert min(periods) >= loop - 0.0005
    # and no slower than the firmware plus this PC's answer (RawPc.write waits LISTEN_DELAY_S
    # + 1 ms) and its wake-ups (a few ms)
    assert statistics.median(periods) < loop + protocol.LISTEN_DELAY_S + 0.001 + 0.005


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
        wait_until(lambda: link.stats()['link_state'] == 'disconnected', 5.0,
                   'the link to close the port it lost')
        emulator.replug()                         # the reopen raises DTR again
        assert emulator.wait_frames(len(emulator.frames) + 30, 5.0)
    finally:
        link.stop()
    assert emulator.counts['dtr_resets'] == 2 and emulator.counts['boots'] >= 6
    executed = [s for s in servos_of(emulator)[:-1]]
    assert_once_in_order(executed, walk_of(table), repeats_allowed=4)
    assert any('reset by opening the port (DTR), as expected' in m for m in events)
    assert sum('restarted while the port was open' in m for m in events) >= 1


def test_the_cable_without_dtr_never_resets(stamp, table):
    emu = stamp(dtr_reset=False)
    commander = Commander(table)
    link = StampLink(emu.link, 9600, commander.next_frame, table.stand_still)
    link.start()
    try:
        assert emu.wait_frames(10, 30.0)
    finally:
        link.stop()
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
def test_with_a_16ms_adapter_the_link_degrades_as_the_readme_says(stamp, table, monkeypatch):
    """Item 7: FTDI's default latency: every frame once, in order, no window missed; pulses
    stretch when a status waits in the adapter (README, "USB latency")."""
    monkeypatch.setattr(link_module, 'is_pty', lambda port: False)
    emu = stamp(adapter_latency=0.016)
    commander = Commander(table)
    commander.run_gait(16, 31, time.monotonic())
    link = StampLink(emu.link, 9600, commander.next_frame, table.stand_still)
    link.start()
    try:
        assert emu.wait_frames(200, 15.0)
    finally:
        link.stop()
    stats = link.stats()
    assert servos_of(emu)[:200] == walk_of(table)[:200]
    assert stats['missed'] == 0, 'the link does not send into closed windows'
    assert stats['late_frames'] > 0, 'statuses wait for the adapter: some frames go late'
    periods = [b.t_sync - a.t_sync for a, b in zip(emu.frames[20:199], emu.frames[21:200])]
    assert statistics.median(periods) > protocol.PULSE_PERIOD   # a lower bound: load only adds


def test_re_sent_frames_are_logged_as_a_count_per_interval():
    log = RetryLog(interval=10.0)
    first = log.retry('missed by the Stamp', 'Stamp missed frame seq 3: sending again', 100.0)
    assert first.startswith('Stamp missed frame seq 3: sending again (more re-sends are')
    lines = [log.retry('missed by the Stamp', f'seq {k}', 100.0 + k * 0.5) for k in range(1, 12)]
    assert lines == [None] * 11   # within the interval: counted, not logged
    assert log.retry('rejected (framing or checksum)', 'seq 20', 109.0) is None
    assert log.flush(109.9) is None
    assert log.flush(110.0) == ('12 frames re-sent in the last 10 s: 11 missed by the Stamp, '
                                '1 rejected (framing or checksum)')
    assert log.flush(120.0) is None   # a quiet interval: the next re-send is a line again
    assert log.retry('missed by the Stamp', 'seq 40', 121.0).startswith('seq 40')
