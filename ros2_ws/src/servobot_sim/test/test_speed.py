"""Speed levels in the model (doc/model.md, "Speed levels"): a gait table's speed axis, gait
codes, the speed layout run by the reference and the kernel alike, and layout mismatches refused
naming the field. The paper's layout is held to today's results by the rest of the suite."""
import types

import numpy as np
import pytest

from servobot_sim import arena_config, batch, bench, gait_tables, genes, model, team_io
from servobot_sim.batch import BatchEvaluator
from servobot_testing.kernel import NOISE_KEY, assert_equal_to_reference, sparse
from servobot_testing.tables import full_table, with_speeds


def speed_genes(rng, paper_genes, high=genes.SPEED_MAX):
    """The speed layout's chromosomes: `paper_genes` with a random speed level per gene."""
    speeds = rng.integers(0, high + 1, paper_genes.shape[:-1] + (1,))
    return np.concatenate([paper_genes, speeds], axis=-1).astype(np.uint8)


def test_gait_codes():
    assert genes.gait_code(16) == 16 and genes.gait_code(16, 2) == 80
    assert genes.gait_code(0, 3) == 0        # stand still is one gait at every speed
    for code in range(genes.GAIT_CODES):
        if genes.gait_turn(code) == 0 and code:
            with pytest.raises(ValueError, match='stand still is gait 0'):
                genes.check_gait(code)
            continue
        assert genes.gait_code(genes.gait_turn(code), genes.gait_speed(code)) == code
    with pytest.raises(ValueError, match=r'speed = 4 is out of range 0\.\.3'):
        genes.gait_code(16, 4)
    assert genes.gait_label(80) == '16 at speed 2' and genes.gait_label(16) == '16'


def test_layouts():
    paper, speed = genes.PAPER, genes.SPEED_LAYOUT
    assert paper.shape == genes.GENOME_SHAPE and paper.bits == 180
    assert speed.shape == (2, 9, 3) and speed.bits == 216 and speed.limits == (31, 31, 3)
    assert genes.layout_named('') is paper and genes.layout_of(np.zeros((4, 2, 9, 3))) is speed
    with pytest.raises(ValueError, match="layout = 'fast' is not a chromosome layout; one of "
                                         'paper, speed'):
        genes.layout_named('fast')
    with pytest.raises(ValueError, match=r'genes has layout speed \(turn, repetitions, speed\), '
                                         r'expected layout paper'):
        genes.validate_genes(np.zeros((2, 9, 3)), layout='paper')
    with pytest.raises(ValueError, match=r'genes\[push\]\[4\]\.speed = 4 is out of range 0\.\.3'):
        bad = np.zeros((2, 9, 3))
        bad[1, 4, 2] = 4
        genes.validate_genes(bad)
    with pytest.raises(ValueError, match=r'c\.approach_cycle\[0\] must be a \(turn, '
                                         r'repetitions\) gene, got \(16, 1, 2\)'):
        genes.genes_from_cycles([(16, 1, 2)] + [(0, 0)] * 8, [(0, 0)] * 9, 'c')
    message = types.SimpleNamespace(turn=16, repetitions=1, speed=2)   # as a Gene message
    with pytest.raises(ValueError, match=r'c\.approach_cycle\[0\]\.speed = 2: a speed level '
                                         'needs the speed layout'):
        genes.genes_from_cycles([message] + [(0, 0)] * 8, [(0, 0)] * 9, 'c')


def test_the_controller_runs_speed_genes_as_gait_codes():
    c = genes.CycleController(genes.genes_from_cycles(
        [(16, 2, 3), (0, 1, 2), (20, 1, 0)] + [(0, 0, 0)] * 6, [(0, 0, 0)] * 9, layout='speed'))
    assert [c.next_gait() for _ in range(5)] == [112, 112, 0, 20, 112]
    assert (c.current_turn, c.current_speed) == (16, 3)


def test_the_speed_table_loads_and_its_speed_zero_is_servobot():
    speed = gait_tables.load_gait_table(gait_tables.SPEED_GAIT_TABLE)
    two = gait_tables.load_gait_table('servobot')
    assert speed.has_speed and speed.codes == 128 and not two.has_speed and two.codes == 32
    zero = speed.without_speeds()
    for name in ('distance', 'turn', 'distance_sd', 'turn_sd'):
        assert np.array_equal(getattr(zero, name), getattr(two, name))
    straight = [speed.steady(genes.gait_code(16, s))[0] for s in range(genes.SPEED_LEVELS)]
    assert straight == sorted(straight, reverse=True) and straight[3] < 0.5 * straight[0]
    again = gait_tables.GaitTable.from_dict(speed.to_dict(), 'again')
    assert again == speed and again.sha256 == speed.sha256
    assert two.sha256 == gait_tables.GaitTable.from_dict(two.to_dict()).sha256
    with pytest.raises(ValueError, match='no speed axis'):
        two.steady(genes.gait_code(16, 1))


@pytest.mark.parametrize('change, message', [
    (lambda d: d['speeds'].pop(), r'speeds must list every speed level 1\.\.3 once, got 2'),
    (lambda d: d['speeds'][1].update(speed=3), r'speeds\[1\]\.speed = 3: list the speed '
                                               r'levels 1\.\.3 in order, expected 2'),
    (lambda d: d['speeds'][0].update(turns=1), r'speeds\[0\]\.turns is not a known key'),
    (lambda d: d['speeds'][2]['gaits'].pop(), r'speeds\[2\]\.gaits must list exactly 31'),
    (lambda d: d['speeds'][2]['gaits'][4].update(distance=-1.0),
     r'speeds\[2\]\.gaits\[4\]\.distance = -1\.0 is out of range'),
    (lambda d: d.update(speeds={'speed': 1}), r'speeds must be a list of \{speed, gaits\}'),
])
def test_a_bad_speed_axis_is_refused_naming_the_field(change, message):
    data = gait_tables.load_gait_table(gait_tables.SPEED_GAIT_TABLE).to_dict()
    change(data)
    with pytest.raises(ValueError, match=message):
        gait_tables.GaitTable.from_dict(data, 'test')


def test_speed_terms_follow_the_rule_of_doc_model(table):
    """A level's first cycle from rest is its own; after another gait, the difference the
    turns show at speed 0; a change of speed alone is steady."""
    base = with_speeds(full_table(table, seed=3), seed=4, full=True)
    deltas = base.transition_deltas()
    assert deltas.shape == (128, 128, 3)
    zero = base.without_speeds().transition_deltas()
    level = base.at_speed(2)
    for turn in (1, 16, 31):
        code = genes.gait_code(turn, 2)
        assert np.allclose(deltas[0, code], level.first[turn] - np.array(level.steady(turn)))
        assert np.array_equal(deltas[8, code], zero[8, turn])
        assert np.array_equal(deltas[genes.gait_code(24, 1), code], zero[24, turn])
        assert not deltas[genes.gait_code(turn, 1), code].any()
        assert np.array_equal(deltas[code, 0], zero[turn, 0])   # the settle after it


@pytest.mark.parametrize('preset, noise, tables', [
    ('classic', 0.0, 'ideal'), ('paper', 0.0, 'full'), ('paper', 1.0, 'full'),
    ('paper', 1.0, 'servobot_speed')])
def test_kernel_equals_reference_with_the_speed_layout(preset, noise, tables, table, rng):
    config = arena_config.ArenaConfig(**{**arena_config.preset_options(preset),
                                         'execution_noise': noise})
    if tables == 'full':
        tables = (with_speeds(full_table(table, seed=5), seed=6, full=True),
                  with_speeds(full_table(table, seed=7, transitions=(4, 16, 28)), seed=8))
    elif tables == 'ideal':
        tables = (with_speeds(table, seed=9),) * 2
    else:   # the lab robot's: its drift takes these approaches past the box, few push
        tables = (gait_tables.load_gait_table(tables),) * 2
    evaluator = BatchEvaluator(config, tables)
    approach = bench.approach_genes
    genes_a = speed_genes(rng, np.concatenate([approach(rng, 300, 'a', config, tables[0]),
                                               sparse(rng, approach(rng, 80, 'a', config)),
                                               bench.random_genes(rng, 120)]))
    genes_b = speed_genes(rng, np.concatenate([approach(rng, 300, 'b', config, tables[1]),
                                               sparse(rng, approach(rng, 80, 'b', config)),
                                               bench.random_genes(rng, 120)]))
    genes_a[:300, genes.APPROACH, :, genes.SPEED] = 0   # aimed at the box, then at speed
    genes_b[:300, genes.APPROACH, :, genes.SPEED] = 0
    team = assert_equal_to_reference(evaluator, genes_a, genes_b, 2, NOISE_KEY)
    assert_equal_to_reference(evaluator, genes_a[:150], None, 1, NOISE_KEY)
    if tables[0].source.startswith('test'):
        assert (team.field('a_pushes') > 0).sum() >= 10   # the contact paths ran
    # the speed field acts: the same genes at speed 0 end elsewhere
    still = genes_a.copy(), genes_b.copy()
    for g in still:
        g[..., genes.SPEED] = 0
    slow = evaluator.run(*still)
    assert (team.state != slow.state).any(axis=1).mean() > 0.5
    # ... and at speed 0 they are the paper's chromosomes on the speed-0 rows
    paper = BatchEvaluator(config, tuple(t.without_speeds() for t in tables))
    assert np.array_equal(paper.run(still[0][..., :2], still[1][..., :2]).state, slow.state)


def test_a_speed_chromosome_needs_a_table_with_a_speed_axis(config, table, rng):
    speed = speed_genes(rng, bench.random_genes(rng, 3))
    with pytest.raises(ValueError, match=r'genes_a: layout speed runs gaits at speed levels '
                                         r'1\.\.3, but the gait table of robot a .* has no '
                                         'speed axis'):
        BatchEvaluator(config, table).run(speed, speed)
    with pytest.raises(ValueError, match=r'genes_b: layout speed .* robot b'):
        model.ArenaModel(config, (with_speeds(table), table), None, speed[0], stage=1)
    mixed = BatchEvaluator(config, with_speeds(table))
    with pytest.raises(ValueError, match=r'robot_b has layout paper .* expected layout speed'):
        team_io.TeamSpec(speed[0], speed[1][..., :2])
    assert mixed.run(speed, speed[..., :2]).fitness.shape == (3,)   # per robot, its own


def test_team_files_hold_the_layout(tmp_path, rng):
    speed = speed_genes(rng, bench.random_genes(rng, 2))
    team = team_io.TeamSpec(speed[0], speed[1], fitness=1.0)
    path = team_io.save_team_yaml(team, tmp_path / 'team.yaml')
    text = path.read_text()
    assert 'layout: speed' in text
    back = team_io.load_team_yaml(path)
    assert back.layout is genes.SPEED_LAYOUT and np.array_equal(back.genes_a, speed[0])
    paper = team_io.TeamSpec(speed[0][..., :2], speed[1][..., :2])
    assert 'layout' not in team_io.team_to_yaml(paper)   # a paper team's file is as before
    path.write_text(text.replace('layout: speed', 'layout: paper'))
    with pytest.raises(ValueError, match=r'robot_a\.approach_cycle\[0\] must be a \[turn, '
                                         r'repetitions\] gene \(layout paper\)'):
        team_io.load_team_yaml(path)
    path.write_text(text.replace('layout: speed', 'layout: fast'))
    with pytest.raises(ValueError, match="layout = 'fast' is not a chromosome layout"):
        team_io.load_team_yaml(path)


def test_the_kernel_runs_the_speed_layout_at_its_pace(config):
    """One compiled kernel serves both layouts (the expansion reads the speed field)."""
    ev = BatchEvaluator(config, with_speeds(gait_tables.load_gait_table('ideal')))
    one = genes.genes_from_cycles([(16, 5, 3)] + [(0, 0, 0)] * 8, [(0, 0, 0)] * 9,
                                  layout='speed')
    seq, length = batch.expand_cycles(one[None])
    assert length[0, 0] == 5 and (seq[0, 0, :5] == genes.gait_code(16, 3)).all()
    assert ev.run(one[None], None, stage=1).steps[0] > 0


def test_messages_carry_the_layout_and_each_genes_speed(rng):
    speed = speed_genes(rng, bench.random_genes(rng, 2))
    team = team_io.TeamSpec(speed[0], speed[1], fitness=3.0, generation=4)
    msg = team_io.team_to_msg(team)
    assert msg.robot_a.layout == 'speed'
    assert [g.speed for g in msg.robot_b.push_cycle] == speed[1][genes.PUSH, :, 2].tolist()
    back = team_io.team_from_msg(msg)
    assert np.array_equal(back.genes_a, speed[0]) and np.array_equal(back.genes_b, speed[1])
    paper = team_io.team_to_msg(team_io.TeamSpec(speed[0][..., :2], speed[1][..., :2]))
    assert paper.robot_a.layout == 'paper'
    paper.robot_a.layout = ''   # as every message from before layouts
    assert team_io.team_from_msg(paper).layout is genes.PAPER
    paper.robot_a.approach_cycle[3].speed = 2
    with pytest.raises(ValueError, match=r'team\.robot_a\.approach_cycle\[3\]\.speed = 2: a '
                                         'speed level needs the speed layout'):
        team_io.team_from_msg(paper)
    msg.robot_b.layout = 'paper'
    with pytest.raises(ValueError, match=r'team\.robot_b\.approach_cycle\[0\] must be|'
                                         r'team\.robot_b\.approach_cycle\[\d\]\.speed'):
        team_io.team_from_msg(msg)
    msg.robot_b.layout = 'fast'
    with pytest.raises(ValueError, match=r"team\.robot_b\.layout = 'fast' is not a "
                                         'chromosome layout'):
        team_io.team_from_msg(msg)


def test_a_trials_record_splits_gait_codes_into_gaits_and_speeds():
    from servobot_msgs.action import RunTeam
    from servobot_sim import team_trial
    rows = [{'a': (10.0 + k, 5.0, 0.0), 'b': (5.0, 10.0 + k, 1.57), 'box': (125.0, 125.0)}
            for k in range(4)]
    record = team_trial.TeamTrial('max_steps', fitness=0.0, predicted_fitness=0.0, steps=3,
                                  rows=rows, gaits={'a': [16, 80, 0], 'b': [16, 16, 16]},
                                  contact={'a': [False] * 3, 'b': [False] * 3})
    result = team_trial.result_msg(RunTeam.Result, record)
    assert list(result.robot_a_gaits) == [16, 16, 0]
    assert list(result.robot_a_speeds) == [0, 2, 0] and list(result.robot_b_speeds) == []
    paper = genes.genes_from_cycles([(16, 9)] + [(0, 0)] * 8, [(0, 0)] * 9)
    back = team_trial.trial_from_result(result, paper, paper)
    assert back.gaits == {'a': [16, 80, 0], 'b': [16, 16, 16]}
    result.robot_a_speeds = [0, 2]
    with pytest.raises(ValueError, match=r'result\.robot_a_speeds holds 2 entries'):
        team_trial.trial_from_result(result, paper, paper)


def test_the_prediction_of_a_speed_team_needs_a_table_with_speeds(rng):
    from servobot_sim import team_trial
    speed = speed_genes(rng, bench.random_genes(rng, 2))
    team = team_io.TeamSpec(speed[0], speed[1])
    assert np.isnan(team_trial.predicted_fitness(team, 200, tables='servobot_full'))
    expected = model.run_trial(speed[0], speed[1], table=gait_tables.SPEED_GAIT_TABLE).fitness
    assert team_trial.predicted_fitness(team, 200) == expected
