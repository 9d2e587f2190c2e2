"""The suite's shared helpers (testing/servobot_testing) do what their docstrings say: a helper
that every test file leans on is worth its own few tests."""
import math
import subprocess
import sys

import pytest

from servobot_msgs.msg import Chromosome, Team
from servobot_sim import genes as sim_genes
from servobot_testing import genes
from servobot_testing.cli import assert_one_line_error
from servobot_testing.fake_log import FakeLog
from servobot_testing.fake_ray import FakeRay, FakeRayError
from servobot_testing.graph import destroyed_when_construction_fails
from servobot_testing.waiting import wait_until


def test_chromosomes_pad_with_skipped_genes_and_default_to_no_push():
    arr = genes.chromosome([(16, 3), (1, 2)])
    assert arr.shape == sim_genes.GENOME_SHAPE and arr.dtype.name == 'uint8'
    assert arr[0, :2].tolist() == [[16, 3], [1, 2]] and not arr[0, 2:].any()
    assert not arr[1].any(), 'push=(): nine skipped genes'
    with pytest.raises(ValueError, match='at most 9 genes, got 10'):
        genes.chromosome([(16, 1)] * 10)
    with pytest.raises(ValueError, match='turn = 40 is out of range'):
        genes.chromosome([(40, 1)])
    msg = genes.chromosome_msg(genes.WALK, [(31, 2)], robot=Chromosome.ROBOT_B, ident=4)
    assert (msg.robot, msg.id, math.isnan(msg.fitness)) == (Chromosome.ROBOT_B, 4, True)
    assert [(g.turn, g.repetitions) for g in msg.approach_cycle] == genes.cycle(genes.WALK)
    assert [(g.turn, g.repetitions) for g in msg.push_cycle][:2] == [(31, 2), (0, 0)]
    assert genes.chromosome_msg([(16, 1)]).robot == Chromosome.ROBOT_A == genes.ROBOT_A
    assert genes.ROBOT_B == Chromosome.ROBOT_B and genes.STAGE_TEAM == Team.STAGE_TEAM
    team = genes.team_msg(genes.chromosome_msg([]), msg)
    assert team.stage == Team.STAGE_TEAM and math.isnan(team.fitness)
    assert team.partner_scheme == '' and team.robot_b.id == 4


def test_wait_until_returns_the_value_or_names_what_it_waited_for():
    calls = []
    assert wait_until(lambda: calls.append(1) or len(calls) >= 3 and 'ready', 5.0, 'x') == \
        'ready'
    with pytest.raises(AssertionError, match='timed out after 0.05 s waiting for the moon'):
        wait_until(lambda: False, 0.05, 'the moon')


def test_fake_ray_returns_in_its_order_fails_and_interrupts_as_asked():
    ray = FakeRay(order=[2, 0, 1], fail=1)
    ray.init(address='auto')
    task = ray.remote(num_cpus=1)(lambda job: job * 10)
    refs = [task.remote(j) for j in (1, 2, 3)]
    done, pending = ray.wait(refs)
    assert [r.index for r in done] == [2] and len(pending) == 2
    assert ray.get(done[0]) == 30 and ray.get(refs[0]) == 10
    with pytest.raises(FakeRayError, match='run 1 broke'):
        ray.get(refs[1])
    assert ray.address == 'auto' and ray.submitted == [1, 2, 3] and ray.returned == [2, 0]
    assert ray.get([refs[0], refs[2]]) == [10, 30]
    interrupted = FakeRay(interrupt_after=0)
    with pytest.raises(KeyboardInterrupt):
        interrupted.wait([])


def test_fake_log_and_the_one_line_error_rule():
    log = FakeLog()
    log.info('a b')
    log.warning('b c')
    log.error('c d')
    assert log.text('warning') == ['b c'] and log.count('c') == 2
    proc = subprocess.run([sys.executable, '-c', 'import sys; print("prog: x = 1 is bad", '
                           'file=sys.stderr); sys.exit(2)'], capture_output=True, text=True)
    assert assert_one_line_error(proc, 'x = 1') == 'prog: x = 1 is bad'
    assert assert_one_line_error(proc, ['prog:', 'is bad']) == 'prog: x = 1 is bad'
    with pytest.raises(AssertionError, match='not in'):
        assert_one_line_error(proc, 'y = 2')
    with pytest.raises(AssertionError, match="'y = 2' not in"):
        assert_one_line_error(proc, ('x = 1', 'y = 2'))


def test_a_failed_constructor_is_seen_to_destroy_its_node_or_not():
    from rclpy.node import Node

    class Fails(Node):
        def __init__(self, destroy, **kwargs):
            super().__init__('fails', **kwargs)
            if destroy:
                self.destroy_node()
            raise ValueError('x = 1 is bad')
    assert destroyed_when_construction_fails(Fails, ValueError, True, match='x = 1') == 1
    assert destroyed_when_construction_fails(Fails, ValueError, False) == 0
    with pytest.raises(pytest.fail.Exception, match='DID NOT RAISE'):
        destroyed_when_construction_fails(Node, ValueError, 'fine')


def test_a_stamp_is_a_process_that_records_what_it_did_and_takes_commands(stamp):
    emulator = stamp()
    assert emulator.proc.poll() is None and emulator.plugged
    emulator.wait(lambda: emulator.counts.get('pulses', 0) >= 5, 10.0, 'five pulses')
    assert emulator.realtime is not None, 'it says whether it got SCHED_FIFO'
    assert emulator.frames == [] and emulator.servos == emulator.stand_still
    assert all(a.t < b.t for a, b in zip(emulator.pulses, emulator.pulses[1:]))
    emulator.unplug()
    assert not emulator.plugged and emulator.events('unplug')
    emulator.replug()
    assert emulator.plugged and emulator.slave_path.startswith('/dev/pts/')
    emulator.set_bumper(True)
    emulator.send_to_pc(b'\x00\x01')
    with pytest.raises(AssertionError, match="unknown control command 'dance'"):
        emulator._control('dance')
    emulator.stop()
    assert emulator.proc is None and emulator.events('stopped')


def test_the_programs_the_suite_starts_see_ctrl_c():
    """However the suite was started (in the background, SIGINT is ignored and inherited), the
    programs its tests start turn Ctrl-C into KeyboardInterrupt (the root conftest.py)."""
    code = 'import signal; print(signal.getsignal(signal.SIGINT) is signal.default_int_handler)'
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                         timeout=60)
    assert out.stdout.strip() == 'True', out.stderr
