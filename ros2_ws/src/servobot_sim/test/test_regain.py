"""The regain layouts (issue 21, "A controller that recovers from a slip"): the switching rules
of genes.CycleController, the bumper's contact in the reference model on hand-placed trials,
the kernel equal to the reference, and the layout carried by team files and the CGA's bits.
The paper's layouts are held to today's results by the rest of the suite."""
import dataclasses
import math
import pathlib

import numpy as np
import pytest

from servobot_sim import arena_config, bench, genes, kernel_helpers, model, team_io
from servobot_sim.batch import BatchEvaluator
from servobot_testing.genes import chromosome, regain_chromosome
from servobot_testing.kernel import NOISE_KEY, assert_equal_to_reference
from servobot_testing.tables import full_table, with_speeds

DATA = pathlib.Path(__file__).resolve().parent / 'data'
N = genes.REGAIN_AFTER
APPROACH, PUSH, REGAIN = genes.APPROACH, genes.PUSH, genes.REGAIN


def test_the_regain_layouts():
    regain, both = genes.REGAIN_LAYOUT, genes.SPEED_REGAIN_LAYOUT
    assert regain.shape == (3, 9, 2) and regain.bits == 270 and regain.regain
    assert both.shape == (3, 9, 3) and both.bits == 324 and both.speed and both.regain
    assert regain.regain_after == both.regain_after == N == 3
    assert not genes.PAPER.regain and genes.PAPER.regain_after == 0
    assert genes.layout_named('regain') is regain and genes.layout_named('speed_regain') is both
    assert genes.layout_of(np.zeros((5, 3, 9, 2))) is regain
    assert genes.layout_of(np.zeros((3, 9, 3))) is both
    with pytest.raises(ValueError, match=r'regain_after = 0 is out of range 1\.\.31'):
        genes.Layout('r', cycles=genes.REGAIN_CYCLE_NAMES, regain_after=0)
    with pytest.raises(ValueError, match=r'regain_after = 2 needs a regain cycle'):
        genes.Layout('r', regain_after=2)
    with pytest.raises(ValueError, match=r'genes\[regain\]\[4\]\.turn = 40 is out of range'):
        bad = np.zeros((3, 9, 2))
        bad[2, 4, 0] = 40
        genes.validate_genes(bad)
    with pytest.raises(ValueError, match=r'c\.regain_cycle must have 9 genes, got 0'):
        genes.genes_from_cycles([(0, 0)] * 9, [(0, 0)] * 9, 'c', 'regain')
    with pytest.raises(ValueError, match=r'c\.regain_cycle has 9 genes: a regain cycle needs a '
                                         r'regain layout \(this chromosome has layout paper\)'):
        genes.genes_from_cycles([(0, 0)] * 9, [(0, 0)] * 9, 'c', 'paper', [(0, 0)] * 9)


@pytest.mark.parametrize('cycle, touched, gap, after, expected', [
    (APPROACH, False, 0, 0, (APPROACH, 0, False)),
    (APPROACH, True, 0, 0, (PUSH, 0, True)),
    (PUSH, False, 0, 0, (PUSH, 0, False)),       # the paper: push for the rest of the trial
    (APPROACH, True, 0, 3, (PUSH, 0, True)),
    (PUSH, True, 2, 3, (PUSH, 0, False)),        # a contact resets the gap
    (PUSH, False, 0, 3, (PUSH, 1, False)),
    (PUSH, False, 2, 3, (REGAIN, 0, True)),      # the third cycle without one
    (PUSH, False, 0, 1, (REGAIN, 0, True)),
    (REGAIN, False, 0, 3, (REGAIN, 0, False)),
    (REGAIN, True, 0, 3, (PUSH, 0, True)),
])
def test_switch_cycle_rules(cycle, touched, gap, after, expected):
    assert genes.switch_cycle(cycle, touched, gap, after) == expected


def run(controller, contacts):
    """(cycle, gene, gait) of each gait cycle; contacts[k]: touch_box() during cycle k."""
    out = []
    for touched in contacts:
        gait = controller.next_gait()
        out.append((controller.cycle, controller.current_gene, gait))
        if touched:
            controller.touch_box()
    return out


def test_the_controller_switches_to_regain_and_back_each_at_its_first_gene():
    c = genes.CycleController(regain_chromosome([(16, 9)], push=[(17, 1), (18, 1), (19, 1)],
                                                regain=[(1, 1), (2, 1), (3, 1)]))
    got = run(c, [False, True] + [True] * 4 + [False] * N + [False] * 4 + [True, False])
    assert got[:2] == [(APPROACH, 0, 16)] * 2
    # contact in cycle 1: push from its first gene; gene 1 of push after contacts
    assert got[2:6] == [(PUSH, 0, 17), (PUSH, 1, 18), (PUSH, 2, 19), (PUSH, 0, 17)]
    # the push cycle goes on for N cycles without a contact, then regain from its first gene
    assert got[6:6 + N] == [(PUSH, 1, 18), (PUSH, 2, 19), (PUSH, 0, 17)]
    assert got[6 + N:10 + N] == [(REGAIN, 0, 1), (REGAIN, 1, 2), (REGAIN, 2, 3), (REGAIN, 0, 1)]
    # a contact during the regain cycle: push again, from its first gene
    assert got[10 + N] == (REGAIN, 1, 2)
    assert got[11 + N] == (PUSH, 0, 17)


def test_a_gap_shorter_than_n_keeps_the_push_cycle():
    c = genes.CycleController(regain_chromosome([(16, 9)], push=[(17, 31)], regain=[(1, 1)]))
    pattern = [True] + ([False] * (N - 1) + [True]) * 10
    assert {cycle for cycle, _, _ in run(c, pattern)[1:]} == {PUSH}
    c.reset()
    assert c.cycle == APPROACH and c.gap == 0


def test_the_papers_controller_never_leaves_the_push_cycle():
    c = genes.CycleController(chromosome([(16, 9)], push=[(17, 1)]))
    got = run(c, [True] + [False] * 40)
    assert {cycle for cycle, _, _ in got[1:]} == {PUSH}


# ------------------------------------------------------------------------------------------
# The reference model, trials placed by hand

BOX = arena_config.ArenaConfig().box_start
H = arena_config.ArenaConfig().half_box


def pusher(layout='regain'):
    """Robot A alone, against the box's bottom face, facing it (+y): its approach walks in."""
    push = [(16, 31)]
    regain = [(1, 2), (31, 2)]
    genes_a = (regain_chromosome([(16, 31)], push, regain, layout) if layout != 'paper'
               else chromosome([(16, 31)], push))
    m = model.ArenaModel(genes_a=genes_a, stage=arena_config.STAGE_APPROACH)
    m.place_robot('a', BOX[0], BOX[1] - H - 2.0, math.pi / 2)
    return m


def states(m, steps):
    out = []
    for _ in range(steps):
        m.advance()
        c = m.a.controller
        out.append((c.cycle, c.current_gene, m.a.bumper))
    return out


def test_a_robot_that_loses_the_box_for_n_cycles_runs_its_regain_cycle_then_pushes_again():
    m = pusher()
    got = states(m, 3)
    assert got[0] == (APPROACH, 0, True)            # walks into the box: its bumper closes
    assert got[1:] == [(PUSH, 0, True)] * 2         # pushes, and keeps in contact
    assert m.box_y > BOX[1]
    # the slip: the box is far from the robot now
    m.place_box(60.0, 60.0)
    got = states(m, N + 3)
    assert got[:N] == [(PUSH, 0, False)] * N
    assert [s[0] for s in got[N:]] == [REGAIN] * 3
    assert [s[1] for s in got[N:]] == [0, 0, 1]     # from its first gene: 2 cycles of each
    # contact again: the box put back against the robot's bumper, within the bumper's reach
    m.place_box(m.a.x, m.a.y + H + 0.4)
    assert kernel_helpers.bumper_closed(m.a.x, m.a.y, m.box_x, m.box_y, H + 0.5)
    gene = m.a.controller.gene
    got = states(m, 1)
    assert got[0][0] == REGAIN and got[0][1] == gene
    got = states(m, 1)
    assert got[0][:2] == (PUSH, 0)


def test_the_bumper_closes_within_its_reach_at_any_heading_in_the_regain_layout_only():
    """Standing still (no path enters the box) 0.4 units from a face, facing away: in the
    regain layout the bumper closes and the push cycle starts; the paper's contact does not."""
    for layout, switched in (('regain', True), ('speed_regain', True), ('paper', False)):
        stand = [(0, 1)]
        genes_a = (regain_chromosome(stand, [(16, 1)], [(1, 1)], layout) if layout != 'paper'
                   else chromosome(stand, [(16, 1)]))
        table = 'servobot_speed' if layout == 'speed_regain' else None
        m = model.ArenaModel(table=table, genes_a=genes_a, stage=arena_config.STAGE_APPROACH)
        m.place_robot('a', BOX[0] + H + 0.4, BOX[1] + 3.0, 0.0)    # right face, facing +x
        m.advance()
        assert m.a.bumper is switched and not m.a.box_contact and m.a.cycle == APPROACH
        m.advance()   # walks away from the box: the push cycle ran, its bumper opened
        assert (m.a.cycle == PUSH) is switched, layout
    m = model.ArenaModel(genes_a=regain_chromosome([(0, 1)], [(16, 1)], [(1, 1)]),
                         stage=arena_config.STAGE_APPROACH)
    m.place_robot('a', BOX[0] + H + 0.6, BOX[1] + 3.0, 0.0)        # beyond the reach
    for _ in range(5):
        m.advance()
    assert m.a.cycle == APPROACH and not m.a.bumper


# ------------------------------------------------------------------------------------------
# The kernel equals the reference

def regain_genes(rng, n, robot, layout, config, table):
    """Box-approaching chromosomes (bench.approach_genes) with random regain cycles; push
    cycles of few repetitions, so that contacts come and go."""
    paper = bench.approach_genes(rng, n, robot, config, table)
    layout = genes.layout_named(layout)
    out = np.zeros((n,) + layout.shape, np.uint8)
    out[:, :2, :, :2] = paper
    out[:, PUSH, :, genes.REPETITIONS] = rng.integers(0, 4, (n, 9))
    out[:, REGAIN, :, genes.TURN] = rng.integers(0, 32, (n, 9))
    out[:, REGAIN, :, genes.REPETITIONS] = rng.integers(0, 5, (n, 9))
    if layout.speed:
        out[:, 1:, :, genes.SPEED] = rng.integers(0, 4, (n, 2, 9))
    return out


def cycles_run(genes_a, genes_b, config, table, noise_key=None):
    """Per trial, the set of (cycle, next cycle) switches either robot made, by the reference."""
    out = []
    for i in range(len(genes_a)):
        key = None if noise_key is None else (*noise_key, i)
        m = model.ArenaModel(config, table, genes_a[i], genes_b[i], noise_key=key)
        last, switches = (APPROACH, APPROACH), set()
        while not m.finished:
            m.advance()
            now = (m.a.cycle, m.b.cycle)
            switches |= {(p, q) for p, q in zip(last, now) if p != q}
            last = now
        out.append(switches)
    return out


@pytest.mark.parametrize('layout, tables, noise', [
    ('regain', 'ideal', 0.0), ('regain', 'spread', 1.0), ('regain', 'full', 1.0),
    ('speed_regain', 'speed', 0.0), ('speed_regain', 'speed_full', 1.0)])
def test_kernel_equals_reference_with_the_regain_layouts(layout, tables, noise, config, table,
                                                         spread_tables, rng):
    config = dataclasses.replace(config, execution_noise=noise)
    tables = {'ideal': (table,) * 2, 'spread': spread_tables,
              'full': (full_table(table, seed=5), full_table(table, seed=7)),
              'speed': (with_speeds(table, seed=9),) * 2,
              'speed_full': (with_speeds(full_table(table, seed=5), seed=6, full=True),
                             with_speeds(full_table(table, seed=7), seed=8))}[tables]
    evaluator = BatchEvaluator(config, tables)
    assert evaluator.noisy == (noise > 0)
    key = NOISE_KEY if noise else None
    a = regain_genes(rng, 400, 'a', layout, config, tables[0])
    b = regain_genes(rng, 400, 'b', layout, config, tables[1])
    result = assert_equal_to_reference(evaluator, a, b, 2, noise_key=key)
    moved = (result.field('box_x') != BOX[0]) | (result.field('box_y') != BOX[1])
    assert moved.mean() > 0.2
    # the switches really ran: to regain and back to push, in some trials
    switches = cycles_run(a[:150], b[:150], config, evaluator.tables, key)
    assert sum((PUSH, REGAIN) in s for s in switches) > 10
    assert sum((REGAIN, PUSH) in s for s in switches) > 3
    for robot in ('a', 'b'):   # stage 1, each robot alone
        args = (a, None) if robot == 'a' else (None, b)
        assert_equal_to_reference(evaluator, *args, 1, noise_key=key)


def test_a_mixed_team_senses_by_each_robots_layout(evaluator, config, table, rng):
    """Each robot's contact is its own layout's: a regain robot beside a paper one."""
    a = regain_genes(rng, 200, 'a', 'regain', config, table)
    b = bench.approach_genes(rng, 200, 'b', config, table)
    result = assert_equal_to_reference(evaluator, a, b, 2)
    assert (result.field('a_cycle') == REGAIN).any() and (result.field('b_pushes') > 0).any()


# ------------------------------------------------------------------------------------------
# The layout carried by team files

def test_team_files_hold_the_regain_cycle_and_old_files_load_as_the_papers(tmp_path, config,
                                                                          table, rng):
    for layout in ('regain', 'speed_regain'):
        a = regain_genes(rng, 1, 'a', layout, config, table)[0]
        b = regain_genes(rng, 1, 'b', layout, config, table)[0]
        path = team_io.save_team_yaml(team_io.TeamSpec(a, b, fitness=12.5), tmp_path / 't.yaml')
        text = path.read_text()
        assert f'layout: {layout}' in text and text.count('regain_cycle:') == 2
        back = team_io.load_team_yaml(path)
        assert back.layout is genes.layout_named(layout)
        assert np.array_equal(back.genes_a, a) and np.array_equal(back.genes_b, b)
        path.write_text(text.replace(f'layout: {layout}', 'layout: paper'))
        with pytest.raises(ValueError, match=r"robot_a: unknown key 'regain_cycle' .*needs a "
                                             r'regain layout'):
            team_io.load_team_yaml(path)
        data = team_io.team_to_dict(back)
        del data['robot_a']['regain_cycle']
        with pytest.raises(ValueError, match=r'robot_a\.regain_cycle is missing \(9 \[turn, '):
            team_io.team_from_dict(data)
    old = team_io.load_team_yaml(DATA / 'team_ideal_seed3.yaml')   # written before layouts
    assert old.layout is genes.PAPER and old.genes_a.shape == (2, 9, 2)


def test_messages_carry_the_regain_cycle(config, table, rng):
    pytest.importorskip('servobot_msgs')
    a = regain_genes(rng, 1, 'a', 'speed_regain', config, table)[0]
    b = regain_genes(rng, 1, 'b', 'speed_regain', config, table)[0]
    msg = team_io.team_to_msg(team_io.TeamSpec(a, b))
    assert msg.robot_a.layout == 'speed_regain' == msg.robot_a.LAYOUT_SPEED_REGAIN
    assert msg.robot_a.LAYOUT_REGAIN == genes.REGAIN_LAYOUT.name
    assert len(msg.robot_a.regain_cycle) == 9
    assert [g.speed for g in msg.robot_b.regain_cycle] == b[REGAIN, :, genes.SPEED].tolist()
    back = team_io.team_from_msg(msg)
    assert np.array_equal(back.genes_a, a) and np.array_equal(back.genes_b, b)
    paper = team_io.team_to_msg(team_io.TeamSpec(a[:2, :, :2], b[:2, :, :2]))
    assert list(paper.robot_a.regain_cycle) == [] and paper.robot_a.layout == 'paper'
    msg.robot_a.regain_cycle = []
    with pytest.raises(ValueError, match=r'team\.robot_a\.regain_cycle must have 9 genes'):
        team_io.team_from_msg(msg)


def test_the_kernel_cache_is_keyed_on_the_controllers_switch():
    """The kernel compiles genes.switch_cycle: an edit to it must recompile, not load a stale
    kernel (batch._SALT hashes its source)."""
    import inspect

    from servobot_sim import batch
    assert inspect.getsource(genes.switch_cycle) in batch._SOURCES
    assert inspect.getsource(kernel_helpers.bumper_closed) in batch._SOURCES
