"""The virtual lab's core: placement, contact through servobot_sim, endurance, the bumper, the
arena's edge, in-process gait runs and team trials, the tracker's view."""
import math
import types

import numpy as np
import pytest

from servobot_bridge import frames
from servobot_lab import calibrate, lab_config, tracker
from servobot_lab import lab as lab_core
from servobot_sim import arena_config, genes, kernel_helpers
from servobot_testing.genes import chromosome

PULSE = 0.025


@pytest.fixture()
def lab():
    return lab_core.Lab()


@pytest.fixture(scope='module')
def table():
    return frames.load_gait_table()


def walk(lab, name, gait, cycles, table):
    for _ in range(cycles):
        for servos in table.cycle(gait):
            lab.pulse(name, servos, PULSE)


def test_reset_puts_everything_at_the_papers_start(lab, table):
    walk(lab, 'a', 16, 2, table)
    lab.reset()
    poses = lab.poses()
    assert poses['a'] == (10.0, 5.0, 0.0)
    assert poses['b'] == (5.0, 10.0, math.pi / 2)
    assert poses['box'] == (125.0, 125.0, 0.0)
    assert not lab.ended and not lab.bumper('a')


@pytest.mark.parametrize('kwargs, message', [
    ({'robot_a': (-1.0, 50.0, 0.0)}, r'robot_a.x = -1 units is outside the arena 0..250'),
    ({'robot_b': (50.0, 251.0, 0.0)}, r'robot_b.y = 251 units is outside the arena 0..250'),
    ({'robot_a': (125.0, 126.0, 0.0)}, r'robot_a: robot a at \(125, 126\) would be inside the '
                                       r'box'),
    ({'robot_a': (50.0, 50.0, 0.0), 'robot_b': (53.0, 50.0, 0.0)},
     r'robot_b: robots a and b would overlap \(centres 3.00 units apart'),
    ({'box': (60.0, 60.0, 0.5)}, r'box.heading = 0.5 must be 0'),
    ({'box': (5.0, 60.0)}, r'box.x = 5 units is out of range 9..241'),
    ({'box': (12.0, 7.0)}, r'box.y = 7 units is out of range 9..241'),
    ({'box': (12.0, 12.0)}, r'box: robot a at \(10, 5\) would be inside the box'),
    ({'robot_a': (math.nan, 5.0, 0.0)}, r'robot_a.x must be a finite number'),
    ({'robot_a': (1.0, 2.0, math.inf)}, r'robot_a.heading must be a finite number'),
    ({'robot_a': 'home'}, r'robot_a must be \(x, y\[, heading\]\)'),
])
def test_bad_placements_are_refused_naming_the_field_and_nothing_moves(lab, kwargs, message):
    before = lab.poses()
    with pytest.raises(ValueError, match=message):
        lab.place(**kwargs)
    assert lab.poses() == before


def test_a_robot_that_is_not_in_the_lab_cannot_be_placed():
    lab = lab_core.Lab(robots=('a',))
    with pytest.raises(ValueError, match=r'robot_b: robot b is not in this lab \(robots: a\)'):
        lab.place(robot_b=(50.0, 50.0, 0.0))
    with pytest.raises(ValueError, match="robots must name 'a', 'b' or both"):
        lab_core.Lab(robots=('c',))
    with pytest.raises(ValueError, match='bumper_reach = 9 is out of range 0..5'):
        lab_config.LabConfig(bumper_reach=9.0)


def test_pushing_alone_halves_the_force_every_gait_cycle(lab, table):
    # walk to a steady gait first, then stand at the box's left face facing it
    lab.place(robot_a=(40.0, 60.0, 0.0), rest_legs=True)
    walk(lab, 'a', 16, 2, table)
    free = []
    for _ in range(3):
        x0 = lab.poses()['a'][0]
        walk(lab, 'a', 16, 1, table)
        free.append(lab.poses()['a'][0] - x0)
    lab.place(robot_a=(116.0, 125.0, 0.0))   # the legs keep their stride
    assert lab.bumper('a')                    # on the face: the switch is closed
    moves, endurance = [], []
    for _ in range(3):
        bx = lab.box_x
        walk(lab, 'a', 16, 1, table)
        moves.append(lab.box_x - bx)
        endurance.append(lab.robot('a').endurance)
    assert endurance == [1, 2, 3]
    stride = np.mean(free)
    load = lab.config.arena.box_load   # the default arena's box loads its pusher
    for e, moved in enumerate(moves):   # a cycle's pushes add up to F (1 - load) / 2^E
        assert moved == pytest.approx(stride * (1.0 - load) / 2 ** e, rel=0.1)
    assert lab.robot('a').pushes > 0 and lab.bumper('a')
    assert lab.box_y == 125.0


def test_a_joint_push_resets_both_robots_endurance(lab, table):
    lab.place(robot_a=(116.0, 121.0, 0.0), robot_b=(116.0, 129.0, 0.0), rest_legs=True)
    lab.robot('a').endurance = lab.robot('b').endurance = 3
    for servos in table.cycle(16) * 2:
        lab.pulse_both({'a': servos, 'b': servos}, PULSE)
    assert lab.joint_pushes > 0
    assert lab.robot('a').endurance == 0 and lab.robot('b').endurance == 0
    assert lab.box_x > 125.0


def test_robots_block_each_other(lab, table):
    lab.place(robot_a=(50.0, 50.0, 0.0), robot_b=(56.5, 50.0, math.pi), rest_legs=True)
    for servos in table.cycle(16) * 3:
        lab.pulse_both({'a': servos, 'b': servos}, PULSE)
    (xa, ya, _), (xb, yb, _) = lab.poses()['a'], lab.poses()['b']
    assert math.hypot(xa - xb, ya - yb) >= 6.0 - 1e-9


def test_leaving_the_arena_ends_the_trial_until_placed_back(lab, table):
    lab.place(robot_a=(3.0, 125.0, math.pi), rest_legs=True)
    walk(lab, 'a', 16, 2, table)
    assert lab.ended == lab_core.END_LEFT_ARENA
    frozen = lab.poses()
    walk(lab, 'a', 16, 1, table)
    assert lab.poses() == frozen          # nothing moves once the trial is over
    lab.place(robot_a=(30.0, 125.0, 0.0))
    assert lab.ended == ''
    walk(lab, 'a', 16, 1, table)
    assert lab.poses()['a'][0] > 35.0


def test_a_cycle_is_29_executed_frames(lab, table):
    robot = lab.robot('a')
    for k, servos in enumerate(table.cycle(16)):
        outcome = lab.pulse('a', servos, PULSE)
        assert outcome.cycle_done == (k == 28)
    lab.pulse('a', table.cycle(16)[0], PULSE, frame=False)   # a held pulse: no new frame
    assert robot.cycles == 1 and robot.frames_in_cycle == 0


def test_run_gaits_records_every_cycle(lab):
    lab.place(robot_a=(60.0, 60.0, 0.0), rest_legs=True)
    run = lab_core.run_gaits(lab, 'a', [(16, 2), (1, 3), (0, 1)])
    assert run.gaits == (16, 16, 1, 1, 1, 0)
    assert run.path.shape == (7, 3) and run.box.shape == (7, 2)
    assert tuple(run.path[0]) == (60.0, 60.0, 0.0)
    assert tuple(run.path[-1]) == lab.poses()['a']
    assert run.path[2, 0] > 75.0                       # two straight cycles
    assert run.path[5, 2] - run.path[2, 2] > math.radians(30)   # three sharp left turns
    assert not any(run.contact) and run.end_reason == ''
    assert run.robot_contact == (False,) * 6


def test_run_gaits_says_in_which_cycle_the_robot_ran_into_the_other(lab):
    # robot b stands 25 units ahead (centres a diameter, 6 units, apart at 19): the second
    # straight cycle (10.7 units each) runs into it, and every one after
    lab.place(robot_a=(60.0, 60.0, 0.0), robot_b=(85.0, 60.0, 0.0), rest_legs=True)
    run = lab_core.run_gaits(lab, 'a', [(16, 4)])
    assert run.robot_contact == (False, True, True, True), run.path[:, 0]
    assert not any(run.contact)
    (xa, ya, _), (xb, yb, _) = lab.poses()['a'], lab.poses()['b']
    assert math.hypot(xa - xb, ya - yb) >= 6.0 - 1e-9
    with pytest.raises(RuntimeError, match='gait 16: the robot ran into the other robot'):
        calibrate.check_lab_run(16, run.end_reason, run.contact, 'start it somewhere',
                                run.robot_contact)


@pytest.mark.parametrize('gaits, message', [
    ([], r'gaits must hold 1..64 genes, got 0'),
    ([(200, 1)], r'gaits\[0\].gait = 200 is out of range 0..127'),
    ([(32, 1)], r'gaits\[0\].gait = 32: stand still is gait 0 at every speed'),
    ([types.SimpleNamespace(turn=40, repetitions=1, speed=0)],
     r'gaits\[0\].turn = 40 is out of range 0..31'),
    ([types.SimpleNamespace(turn=16, repetitions=1, speed=5)],
     r'gaits\[0\].speed = 5 is out of range 0..3'),
    ([(16, 1), (16, 0)], r'gaits\[1\].repetitions = 0 is out of range 1..31'),
    ([(16, 32)], r'gaits\[0\].repetitions = 32 is out of range 0..31'),
    ([16], r'gaits\[0\] must be a \(gait, repetitions\) pair'),
    ('16', 'gaits must be a list'),
])
def test_run_gaits_refuses_bad_sequences(lab, gaits, message):
    with pytest.raises(ValueError, match=message):
        lab_core.run_gaits(lab, 'a', gaits)


def test_run_team_is_a_paper_trial_scored_by_servobot_sim(lab):
    team = chromosome([(16, 3), (24, 2)], [(16, 5)]), chromosome([(26, 2), (16, 4)], [(20, 2)])
    trial = lab_core.run_team(lab, *team, max_steps=40)
    assert trial.stage == arena_config.STAGE_TEAM and 1 <= trial.steps <= 40
    assert trial.end_reason in (lab_core.END_MAX_STEPS, lab_core.END_LEFT_ARENA)
    bx, by = trial.paths['box'][-1]
    assert trial.fitness == kernel_helpers.trial_fitness(bx, by, 2, 0, 250.0, 125.0, 125.0)
    assert tuple(trial.paths['a'][0]) == (10.0, 5.0, 0.0)
    assert len(trial.gaits['a']) == trial.steps == len(trial.paths['a']) - 1
    assert trial.gaits['a'][:5] == [16, 16, 16, 24, 24]
    again = lab_core.run_team(lab_core.Lab(), *team, max_steps=40)
    assert np.array_equal(again.paths['a'], trial.paths['a'])   # seeded: trials repeat


def test_the_bumper_starts_the_push_cycle_at_the_next_gait_cycle(lab):
    lab.place(robot_a=(100.0, 125.0, 0.0), rest_legs=True)
    approach = chromosome([(16, 31)], [(0, 31)])   # walk at the box, then stand still
    trial = lab_core.run_team(lab, genes_a=approach, max_steps=6, from_start_poses=False)
    assert trial.stage == arena_config.STAGE_APPROACH
    first = trial.contact['a'].index(True)
    assert trial.cycle['a'][first] == genes.APPROACH      # the cycle of the contact runs on
    assert trial.gaits['a'][:first + 1] == [16] * (first + 1)
    assert set(trial.gaits['a'][first + 1:]) == {0}       # then the push cycle: stand still
    assert trial.cycle['a'][first + 1] == genes.PUSH
    assert trial.paths['box'][-1][0] > 125.0


def test_a_trial_from_where_they_stand_at_the_edge_is_refused_and_runs_nothing(lab):
    lab.place(robot_a=(1.0, 100.0, math.pi), rest_legs=True)   # 1 cm from the edge, facing out
    team = chromosome([(16, 31)]), chromosome([(16, 31)])
    before = lab.poses()
    with pytest.raises(ValueError, match=r'robot_a stands at \(0.010, 1.000\) m, too close to '
                       'its edge to take a step'):
        lab_core.run_team(lab, *team, max_steps=5, from_start_poses=False)
    assert lab.poses() == before and not lab.ended
    assert lab_core.run_team(lab, *team, max_steps=1).steps == 1   # from the start poses: runs


def test_a_stage_1_trial_takes_the_partner_out_of_the_arena(lab):
    before_b = lab.poses()['b']
    trial = lab_core.run_team(lab, genes_b=chromosome([(16, 31)]), max_steps=3)
    assert trial.stage == arena_config.STAGE_APPROACH and set(trial.paths) == {'b', 'box'}
    assert lab.poses()['b'] != before_b and lab.poses()['a'] == (10.0, 5.0, 0.0)


def test_run_team_refuses_bad_input(lab):
    with pytest.raises(ValueError, match='needs genes_a, genes_b or both'):
        lab_core.run_team(lab)
    with pytest.raises(ValueError, match='max_steps must be an integer in 1..100000'):
        lab_core.run_team(lab, chromosome([(16, 1)]), max_steps=0)
    with pytest.raises(ValueError, match=r'genes_a\[approach\]\[0\].turn = 40'):
        lab_core.run_team(lab, np.array([[[40, 1]] * 9, [[0, 0]] * 9]))
    stopped = lab_core.run_team(lab, chromosome([(16, 31)]), max_steps=50,
                                should_stop=lambda: True)
    assert stopped.end_reason == 'cancelled' and stopped.steps == 0


def test_the_tracker_is_exact_by_default_and_noisy_or_late_when_asked():
    pose = {'a': (1.0, (10.0, 20.0, 0.5))}
    assert tracker.Tracker().capture(1.0, pose) == {'a': (1.0, (10.0, 20.0, 0.5))}
    late = tracker.Tracker(latency=0.1)
    assert late.capture(1.05, pose) == {}
    assert late.capture(1.1, {}) == {'a': (1.0, (10.0, 20.0, 0.5))}
    noisy = [tracker.Tracker(noise=0.5, heading_noise=0.01, seed=s) for s in (3, 3, 4)]
    seen = [t.capture(1.0, pose)['a'][1] for t in noisy]
    assert seen[0] == seen[1] != seen[2] and seen[0] != (10.0, 20.0, 0.5)
    with pytest.raises(ValueError, match='tracker_latency = -1 is out of range 0..5'):
        tracker.Tracker(latency=-1.0)


def test_the_fast_pulse_is_the_stamps_period():
    from servobot_bridge import protocol
    assert lab_core.fast_pulse_s() == protocol.pulse_period(protocol.DEFAULT_BAUD,
                                                            protocol.DEFAULT_STOP_BITS)
    assert lab_core.fast_pulse_s(4800, 2) > lab_core.fast_pulse_s(9600, 2)


def test_resolve_contact_is_resolve_step_for_displacement_callers():
    """The lab's contact: the kernel's resolve_step without the contact turn, on the lab's own
    rules."""
    import dataclasses
    args = (120.0, 116.0, 2.5, 4.0, 1.0, True, 40.0, 40.0, 0.0, 0.0, 1.0, True, 125.0, 125.0,
            9.0, 36.0)
    classic = arena_config.ArenaConfig(**arena_config.preset_options('classic'))
    rules = dataclasses.replace(classic, box_load=0.3, face_friction=0.2,
                                contact_turn=20.0).contact_rules
    full = kernel_helpers.resolve_step(*args[:4], 1.0, 0.0, args[4], args[5], *args[6:10],
                                       1.0, 0.0, *args[10:], (rules[0], 1.0, 0.0, *rules[3:]))
    short = lab_core.resolve_contact(*args, rules)
    assert short == (full[0], full[1], full[2], full[3], full[6], full[7], full[8], full[9],
                     full[12], full[13])
    assert short[1] == pytest.approx(125.0 + 4.0 * 0.7)   # the load applies


def test_the_models_bumper_rule_is_the_labs(lab):
    """The regain layouts' contact in the model (kernel_helpers.bumper_closed, reach
    arena_config.BUMPER_REACH) is the lab's bumper: near a face at any heading, not beyond."""
    assert arena_config.BUMPER_REACH == lab_config.LabConfig().bumper_reach
    reach = lab.half_box + arena_config.BUMPER_REACH
    rng = np.random.default_rng(5)
    for _ in range(200):
        x, y = rng.uniform(125.0 - 11.0, 125.0 + 11.0, 2)
        if max(abs(x - 125.0), abs(y - 125.0)) < lab.half_box:
            continue   # a robot is never placed inside the box
        lab.place(robot_a=(float(x), float(y), float(rng.uniform(-math.pi, math.pi))),
                  robot_b=(20.0, 20.0, 0.0), box=(125.0, 125.0))
        assert lab.bumper('a') == kernel_helpers.bumper_closed(x, y, 125.0, 125.0, reach)


def test_a_regain_chromosome_switches_on_the_labs_bumper(lab):
    """The lab's trial drives genes.CycleController from its debounced bumper, as the bridge
    does: N push gait cycles without it closing start the regain cycle at its first gene, and
    the bumper closing again (the box put back beside the robot by hand) the push cycle."""
    n = genes.REGAIN_AFTER
    chromosome_a = genes.genes_from_cycles(
        [(16, 31)] + [(0, 0)] * 8, [(1, 4), (16, 6)] + [(0, 0)] * 7, layout='regain',
        regain_cycle=[(31, 31)] + [(0, 0)] * 8)
    lab.place(robot_a=(105.0, 125.0, 0.0), robot_b=(20.0, 20.0, 0.0), box=(125.0, 125.0))
    put_back = 12

    def on_cycle(step, solo, contact):
        if step == put_back:
            x, y, _ = solo.robots['a'].pose
            solo.place(box=(x + solo.half_box + 0.3, y))   # within the bumper's reach

    trial = lab_core.run_team(lab, chromosome_a, None, max_steps=put_back + 3,
                              from_start_poses=False, on_cycle=on_cycle)
    cycle, gaits, contact = trial.cycle['a'], trial.gaits['a'], trial.contact['a']
    first_gap = contact.index(False)          # the turn of the push cycle leaves the box
    assert all(contact[:first_gap]) and cycle[0] == genes.APPROACH
    assert not any(contact[first_gap:put_back])
    start = first_gap + n                     # N gait cycles without the bumper closing
    assert cycle[start - 1] == genes.PUSH and cycle[start] == genes.REGAIN
    assert gaits[start] == 31 and set(cycle[start:put_back + 1]) == {genes.REGAIN}
    assert contact[put_back]                  # closed during cycle 12 ...
    assert cycle[put_back + 1] == genes.PUSH and gaits[put_back + 1] == 1   # ... push, gene 0
