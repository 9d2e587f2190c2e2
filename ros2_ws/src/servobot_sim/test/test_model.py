"""The scalar reference model pins the paper's facts (and our documented rules): in the classic
arena on the ideal table, named, whatever the defaults are (the options' rules: test_options)."""
import math

import numpy as np
import pytest

from servobot_sim import arena_config, gait_tables, genes
from servobot_sim.arena_config import ArenaConfig
from servobot_sim.kernel_helpers import trial_fitness
from servobot_sim.model import ArenaModel, run_trial
from servobot_testing.genes import chromosome

STRAIGHT = genes.TURN_STRAIGHT
UP, RIGHT, LEFT = math.pi / 2, 0.0, math.pi
IDEAL = gait_tables.load_gait_table('ideal')


def classic(**fields):
    """The classic arena (every option off) with these fields."""
    return ArenaConfig(**arena_config.preset_options('classic'), **fields)


def commanded(stage=2, present=None, config=None, table=None):
    """A model whose robots have no genes: they walk the gaits given to step() (classic arena,
    ideal table unless given)."""
    return ArenaModel(classic() if config is None else config, IDEAL if table is None else table,
                      stage=stage, present=present)


# ---------------------------------------------------------------- start poses and walking

def test_start_poses_are_the_papers(config, table):
    m = ArenaModel(config, table)
    assert (m.a.x, m.a.y, m.a.heading) == (10.0, 5.0, 0.0)
    assert (m.a.hx, m.a.hy) == (1.0, 0.0)
    assert (m.b.x, m.b.y) == (5.0, 10.0)
    assert (m.b.hx, m.b.hy) == (0.0, 1.0)
    assert m.b.heading == pytest.approx(math.pi / 2, abs=1e-15)
    assert (m.box_x, m.box_y) == (125.0, 125.0)
    assert (config.arena_size, config.box_size, config.robot_diameter) == (250.0, 18.0, 6.0)
    assert config.max_steps == 200
    snap = m.snapshot()
    assert snap.step == 0 and not snap.finished and snap.fitness == 0.0


@pytest.mark.parametrize('n', [1, 7, 20])
def test_walking_straight_ends_where_the_table_says(table, n):
    d = table.distance[STRAIGHT]
    straight = chromosome([(STRAIGHT, 10)])
    m = ArenaModel(classic(), table, straight, straight)
    for _ in range(n):
        m.step()
    assert (m.a.x, m.a.y) == (10.0 + n * d, 5.0)
    assert (m.b.x, m.b.y) == (5.0, 10.0 + n * d)
    assert m.steps == n


@pytest.mark.parametrize('gait', [1, 9, 15, 17, 24, 31])
def test_turning_gait_follows_the_tables_arc(table, gait):
    m = commanded(stage=1, present=('a',))
    m.place_robot('a', 60.0, 60.0, 0.3)
    d, turn = table.distance[gait], math.radians(table.turn[gait])
    x, y, heading = 60.0, 60.0, 0.3
    for _ in range(12):
        m.step({'a': gait})
        x += d * math.cos(heading + turn / 2)
        y += d * math.sin(heading + turn / 2)
        heading += turn
    assert (m.a.x, m.a.y) == (pytest.approx(x, abs=1e-9), pytest.approx(y, abs=1e-9))
    wrapped = math.remainder(m.a.heading - heading, 2 * math.pi)
    assert wrapped == pytest.approx(0.0, abs=1e-9)
    assert math.hypot(m.a.hx, m.a.hy) == pytest.approx(1.0, abs=1e-12)


def test_a_users_gait_table_file_is_used(tmp_path):
    rows = '\n'.join(f'  - {{gait: {g}, distance: {2.5 if g == STRAIGHT else 1.0}, '
                     f'turn: {0.0 if g == STRAIGHT else (16 - g) * 2.0}}}'
                     for g in range(1, 32))
    path = tmp_path / 'measured.yaml'
    path.write_text(f'description: measured on my robot\ngaits:\n{rows}\n')
    table = gait_tables.load_gait_table(path)
    assert table.distance[STRAIGHT] == 2.5 and table.turn[1] == 30.0
    m = commanded(stage=1, present=('a',), table=table)
    for _ in range(4):
        m.step({'a': STRAIGHT})
    assert (m.a.x, m.a.y) == (20.0, 5.0)


def test_stand_still_gait_does_not_move(table):
    m = commanded()
    for _ in range(5):
        m.step({'a': 0})
    assert (m.a.x, m.a.y, m.a.hx, m.a.hy) == (10.0, 5.0, 1.0, 0.0)
    assert (m.b.x, m.b.y) == (5.0, 10.0)


# ---------------------------------------------------------------- pushing and endurance

def pusher_below_box(stage=1):
    """Robot A alone, on the middle of the box's bottom face, facing +y."""
    m = commanded(stage=stage, present=('a',) if stage == 1 else None)
    m.place_robot('a', 125.0, 116.0, UP)
    return m


def test_lone_pushes_halve_with_endurance_and_a_rest_does_not_reset_it(table):
    m = pusher_below_box()
    d = table.distance[STRAIGHT]
    box_y, moves = [], []
    for _ in range(4):
        before = m.box_y
        m.step({'a': STRAIGHT})
        moves.append(m.box_y - before)
        box_y.append(m.box_y)
        assert m.a.pushing and m.a.box_contact
        assert m.a.y == m.box_y - 9.0  # it sits on the face
    # F = 5 each step (the robot walks 5 past the face); the box moves F / 2^E, E = 0, 1, 2, 3
    assert moves == [d, d / 2, d / 4, d / 8]
    assert box_y == [130.0, 132.5, 133.75, 134.375]
    assert m.a.endurance == 4
    m.step({'a': 0})               # resting does not restore a lone robot's strength
    assert m.a.endurance == 4 and not m.a.pushing
    before = m.box_y
    m.step({'a': STRAIGHT})
    assert m.box_y - before == d / 16
    assert m.a.endurance == 5


def test_joint_push_has_full_force_and_resets_both_endurances():
    m = pusher_below_box(stage=2)
    m.place_robot('b', 116.0, 138.0, RIGHT)  # on the left face's line, 6+ away from A
    m.step({'a': STRAIGHT, 'b': 0})
    m.step({'a': STRAIGHT, 'b': 0})
    assert m.a.endurance == 2 and m.b.endurance == 0
    assert (m.box_x, m.box_y) == (125.0, 132.5)
    m.step({'a': STRAIGHT, 'b': STRAIGHT})  # both push: full F each, different faces add
    assert m.a.pushing and m.b.pushing and m.joint_pushes == 1
    assert (m.box_x, m.box_y) == (130.0, 137.5)
    assert m.a.endurance == 0 and m.b.endurance == 0
    assert (m.b.x, m.a.y) == (m.box_x - 9.0, m.box_y - 9.0)


def test_joint_push_on_one_face_moves_the_box_by_the_larger_push():
    m = commanded()
    m.place_robot('a', 120.0, 116.0, UP)
    m.place_robot('b', 130.0, 113.0, UP)   # 3 units short of the face
    m.step({'a': STRAIGHT, 'b': STRAIGHT})
    assert m.joint_pushes == 1
    assert m.box_y == 130.0                # max(5, 2), not the sum
    assert m.a.y == 121.0 and m.b.y == 118.0  # b is not carried further than it walked


def test_robot_slides_along_the_face_and_keeps_its_tangential_motion():
    m = pusher_below_box()
    m.place_robot('a', 120.0, 113.0, math.pi / 4)
    hx, hy = m.a.hx, m.a.hy
    m.step({'a': STRAIGHT})
    force = (113.0 + 5.0 * hy) - 116.0
    assert m.a.pushing
    assert m.box_y == 125.0 + force and m.box_x == 125.0
    assert m.a.x == 120.0 + 5.0 * hx       # slid along the face
    assert m.a.y == m.box_y - 9.0          # on the moved face


def test_robot_slips_off_the_end_of_the_face():
    m = pusher_below_box()
    m.place_robot('a', 129.5, 115.5, math.radians(20))
    m.step({'a': STRAIGHT})
    assert m.a.pushing and m.a.x > m.box_x + 9.0   # past the corner, on the face's line
    m.step({'a': STRAIGHT})
    assert not m.a.pushing and m.box_y == pytest.approx(125.0 + (115.5 + 5 * m.a.hy) - 116.0,
                                                        abs=1.0)


def test_walking_along_a_face_or_away_from_it_does_not_push():
    m = pusher_below_box()
    m.place_robot('a', 118.0, 116.0, RIGHT)   # on the bottom face, walking along it
    m.step({'a': STRAIGHT})
    assert not m.a.box_contact and m.a.x == 123.0 and m.box_y == 125.0
    m.place_robot('a', 125.0, 116.0, -UP)     # on the face, walking away
    m.step({'a': STRAIGHT})
    assert not m.a.box_contact and m.a.y == 111.0


def test_a_robot_the_box_is_pushed_onto_goes_to_the_nearest_face():
    m = pusher_below_box(stage=2)
    m.place_robot('b', 125.0, 136.0, UP)       # just above the top face, standing
    m.step({'a': STRAIGHT, 'b': 0})
    assert m.box_y == 130.0
    assert (m.b.x, m.b.y) == (125.0, 139.0)   # put back on the top face
    assert m.b.box_contact and not m.b.pushing and m.b.endurance == 0


# ---------------------------------------------------------------- controller

def test_cycle_switches_to_push_at_the_next_gait_cycle_after_contact(table):
    config = classic(start_a=(125.0, 100.0, UP))
    a = chromosome([(STRAIGHT, 31)], [(1, 31)])
    result = run_trial(a, None, stage=1, config=config, table=table, record=True)
    path = result.trajectory.robots['a']
    # y = 100, 105, 110, 115, 120: the 4th gait cycle crosses the face at y = 116
    first = int(np.argmax(path.box_contact))
    assert first == 4
    assert path.gait[1:5].tolist() == [STRAIGHT] * 4
    assert path.cycle[4] == genes.APPROACH    # the switch waits for the gait cycle's end
    assert path.gait[5] == 1 and path.cycle[5] == genes.PUSH
    assert set(path.gait[5:].tolist()) == {1}


def test_all_zero_repetitions_stand_still_and_never_hang(table):
    zero = np.zeros(genes.GENOME_SHAPE, np.uint8)
    result = run_trial(zero, zero, config=classic(), table=table, record=True)
    assert result.steps == 200 and result.fitness == 0.0
    assert (result.final.a.x, result.final.a.y) == (10.0, 5.0)
    assert set(result.trajectory.robots['b'].gait.tolist()) == {0}


def test_zero_repetition_genes_are_skipped(table):
    a = chromosome([(5, 0), (STRAIGHT, 2), (9, 0), (20, 1)])
    result = run_trial(a, None, stage=1, config=classic(), table=table, record=True)
    assert result.trajectory.robots['a'].gait[1:9].tolist() == [16, 16, 20] * 2 + [16, 16]


# ---------------------------------------------------------------- trial end

def test_trial_ends_at_max_steps(table):
    circle = chromosome([(1, 1)])   # tight circles: never leaves the arena
    config = classic(start_b=(100.0, 100.0, 0.0))
    result = run_trial(circle, circle, config=config, table=table)
    assert result.steps == 200 and result.final.finished
    short = run_trial(circle, circle, config=classic(start_b=(100.0, 100.0, 0.0), max_steps=17),
                      table=table)
    assert short.steps == 17


def test_trial_ends_when_a_robot_leaves_the_arena(table):
    straight = chromosome([(STRAIGHT, 31)])
    config = classic(start_a=(10.0, 5.0, -UP))
    result = run_trial(straight, straight, config=config, table=table, record=True)
    # y = 5 -> 0 (still inside: the arena is closed) -> -5, out: the trial ends after step 2
    assert result.steps == 2 and result.final.a.y == -5.0
    solo_b = run_trial(None, straight, stage=1,
                       config=classic(start_b=(5.0, 10.0, LEFT)), table=table)
    assert solo_b.steps == 2


def test_trial_ends_when_the_box_leaves_the_arena_and_fitness_holds_it_to_the_arena():
    m = commanded(stage=1, present=('a',))
    m.place_box(125.0, 246.0)
    m.place_robot('a', 125.0, 237.0, UP)
    m.step({'a': STRAIGHT})
    assert m.finished and m.steps == 1 and m.box_y == 251.0
    assert m.fitness() == 250.0


def test_the_maximum_fitness_15625_when_the_box_is_driven_into_the_corner():
    m = commanded()
    m.place_box(248.0, 248.0)
    m.place_robot('a', 250.0, 239.0, UP)     # bottom face
    m.place_robot('b', 239.0, 250.0, RIGHT)  # left face
    m.step({'a': STRAIGHT, 'b': STRAIGHT})
    assert m.finished and (m.box_x, m.box_y) == (253.0, 253.0)
    assert m.fitness() == 15625.0 == 125.0 ** 2


# ---------------------------------------------------------------- fitness

def test_stage_1_fitness():
    args = (250.0, 125.0, 125.0)
    assert trial_fitness(130.0, 140.0, 1, 0, *args) == 140.0   # A scores y
    assert trial_fitness(130.0, 140.0, 1, 1, *args) == 130.0   # B scores x
    assert trial_fitness(130.0, 120.0, 1, 0, *args) == 0.0     # moved -y: nothing
    assert trial_fitness(125.0, 260.0, 1, 1, *args) == 0.0
    assert trial_fitness(125.0, 260.0, 1, 0, *args) == 250.0   # held to the arena


def test_stage_1_trial_scores_the_lone_robots_axis():
    m = pusher_below_box()
    for _ in range(3):
        m.step({'a': STRAIGHT})
    assert m.fitness() == m.box_y == 133.75
    m = commanded(stage=1, present=('b',))
    m.place_robot('b', 116.0, 125.0, RIGHT)
    m.step({'b': STRAIGHT})
    assert m.fitness() == m.box_x == 130.0
    m = commanded(stage=1, present=('b',))
    m.place_robot('b', 125.0, 116.0, UP)     # B pushing +y scores nothing
    m.step({'b': STRAIGHT})
    assert m.box_y == 130.0 and m.fitness() == 0.0


def test_stage_2_fitness(rng):
    args = (250.0, 125.0, 125.0)
    assert trial_fitness(135.0, 140.0, 2, 0, *args) == 150.0
    assert trial_fitness(120.0, 240.0, 2, 0, *args) == 0.0
    assert trial_fitness(140.0, 125.0, 2, 0, *args) == 0.0
    assert trial_fitness(300.0, 400.0, 2, 0, *args) == 15625.0
    values = [trial_fitness(x, y, 2, 0, *args) for x, y in rng.uniform(-50, 300, (2000, 2))]
    assert 0.0 <= min(values) and max(values) <= 15625.0


def test_team_trial_fitness_is_the_product():
    m = pusher_below_box(stage=2)
    m.place_robot('a', 118.0, 116.0, UP)
    m.place_robot('b', 116.0, 132.0, RIGHT)
    m.step({'a': STRAIGHT, 'b': STRAIGHT})
    assert m.fitness() == (130.0 - 125.0) * (130.0 - 125.0)


# ---------------------------------------------------------------- robot-robot contact

def test_robots_walking_into_each_other_both_stay_but_still_turn(table):
    m = commanded()
    m.place_robot('a', 100.0, 50.0, RIGHT)
    m.place_robot('b', 108.0, 50.0, LEFT)
    m.step({'a': 15, 'b': 17})
    assert (m.a.x, m.a.y, m.b.x, m.b.y) == (100.0, 50.0, 108.0, 50.0)
    assert m.a.heading == pytest.approx(math.radians(table.turn[15]), abs=1e-12)
    assert m.b.heading == pytest.approx(math.pi + math.radians(table.turn[17]), abs=1e-12)


def test_walking_into_a_standing_robot_is_blocked_but_an_absent_one_is_not():
    straight = chromosome([(STRAIGHT, 31)])
    config = classic(start_b=(20.0, 5.0, 0.0))
    zero = np.zeros(genes.GENOME_SHAPE, np.uint8)
    team = ArenaModel(config, IDEAL, straight, zero)
    team.step()
    assert team.a.x == 10.0               # 15 would be 5 < 6 from B at 20
    alone = ArenaModel(config, IDEAL, straight, None, stage=1)
    for _ in range(5):
        alone.step()
    assert alone.a.x == 35.0              # B is absent: A walks through its start


def test_overlapping_robots_may_move_apart():
    m = commanded()
    m.place_robot('a', 100.0, 50.0, LEFT)
    m.place_robot('b', 103.0, 50.0, RIGHT)
    m.step({'a': 1, 'b': 0})               # A ends < 6 from B, but farther than before
    assert m.a.x < 100.0
    m.place_robot('a', 100.0, 50.0, RIGHT)
    m.step({'a': 1, 'b': 0})               # toward B: refused
    assert m.a.x == 100.0


def corner_pushers(heading_a, heading_b):
    """A on the middle of the box's bottom face, B on the middle of its left face."""
    m = commanded()
    m.place_robot('a', 125.0, 116.0, heading_a)
    m.place_robot('b', 116.0, 125.0, heading_b)
    return m


def test_pushers_at_the_corner_push_jointly_step_after_step(table):
    # Heading 45 degrees, each keeps pace with its face as the partner's push moves it sideways.
    m = corner_pushers(math.pi / 4, math.pi / 4)
    d = table.distance[STRAIGHT]
    for step in range(1, 6):
        box_x, box_y = m.box_x, m.box_y
        m.step({'a': STRAIGHT, 'b': STRAIGHT})
        assert m.a.pushing and m.b.pushing and m.joint_pushes == step
        assert m.a.endurance == 0 and m.b.endurance == 0
        assert m.box_x - box_x == pytest.approx(d * m.b.hx, abs=1e-12)
        assert m.box_y - box_y == pytest.approx(d * m.a.hy, abs=1e-12)
        assert m.a.y == pytest.approx(m.box_y - 9.0, abs=1e-12)   # on the moved faces
        assert m.b.x == pytest.approx(m.box_x - 9.0, abs=1e-12)
        assert math.dist((m.a.x, m.a.y), (m.b.x, m.b.y)) == pytest.approx(math.hypot(9.0, 9.0))


def test_pushers_walking_straight_into_the_corner_are_stopped_by_their_final_places():
    # A pusher keeps its tangential place while the box slides past it: after this joint push A
    # would stand at (125, 121) and B at (121, 125), both 4 from the moved corner, 5.66 apart.
    m = corner_pushers(UP, RIGHT)
    for _ in range(3):
        m.step({'a': STRAIGHT, 'b': STRAIGHT})
    assert (m.a.x, m.a.y, m.b.x, m.b.y) == (125.0, 116.0, 116.0, 125.0)
    assert (m.box_x, m.box_y) == (125.0, 125.0) and m.joint_pushes == 0
    assert not (m.a.box_contact or m.b.box_contact)


def test_a_lone_pushers_walked_end_inside_the_box_does_not_block_its_partner(table):
    m = commanded()
    m.place_robot('a', 125.0, 116.0, math.radians(110))  # pushes the bottom face, sliding left
    m.place_robot('b', 96.0, 134.0, RIGHT)               # walks to the left face
    d = table.distance[STRAIGHT]
    for _ in range(3):
        m.step({'a': STRAIGHT, 'b': STRAIGHT})
    assert m.a.endurance == 3 and not m.b.box_contact
    walked_a = (m.a.x + d * m.a.hx, m.a.y + d * m.a.hy)
    face_y = m.box_y - 9.0
    m.step({'a': STRAIGHT, 'b': STRAIGHT})
    # The box moved 1/8 of A's walk, so A's walked end lies inside the box, within 6 of B on
    # the left face's line; judged on it, the pair would lock for good. A really stands on the
    # moved bottom face, farther away.
    assert (m.b.x, m.b.y) == (116.0, 134.0)
    assert math.dist(walked_a, (m.b.x, m.b.y)) < 6.0
    assert m.a.pushing and m.a.endurance == 4
    assert m.box_y - face_y - 9.0 == pytest.approx((walked_a[1] - face_y) / 8, abs=1e-12)
    assert (m.a.x, m.a.y) == (walked_a[0], m.box_y - 9.0)
    assert math.dist((m.a.x, m.a.y), (m.b.x, m.b.y)) > 9.0
    box_y = m.box_y
    m.step({'a': STRAIGHT, 'b': STRAIGHT})                # B arrives: a joint push
    assert m.a.pushing and m.b.pushing and m.joint_pushes == 1
    assert m.a.endurance == 0 and m.b.endurance == 0
    assert m.box_x == 130.0 and m.box_y - box_y == pytest.approx(d * m.a.hy, abs=1e-12)
    assert math.dist((m.a.x, m.a.y), (m.b.x, m.b.y)) >= 6.0


def test_a_step_whose_final_places_would_overlap_is_cancelled():
    m = pusher_below_box(stage=2)           # B stands far away, at its start
    m.step({'a': STRAIGHT, 'b': 0})         # A pushes alone: box (125, 130), A (125, 121), E = 1
    m.place_robot('b', 133.0, 118.5, LEFT)  # below the box, walking along it
    m.step({'a': STRAIGHT, 'b': STRAIGHT})
    # Tentatively the box moves 2.5 and A stops on the face at (125, 123.5), 5.83 from B's end
    # (128, 118.5), though the walked ends are 8.08 apart: both translations are cancelled.
    assert (m.a.x, m.a.y, m.b.x, m.b.y) == (125.0, 121.0, 133.0, 118.5)
    assert (m.box_x, m.box_y) == (125.0, 130.0)
    assert not (m.a.pushing or m.a.box_contact or m.b.box_contact)
    assert m.a.endurance == 1               # no push, no change: only a joint push resets E


# ---------------------------------------------------------------- API and bad input

def test_gait_commands_only_for_robots_without_genes():
    m = ArenaModel(classic(), IDEAL, chromosome([(STRAIGHT, 1)]), None, stage=2)
    with pytest.raises(ValueError, match=r'gaits\[a\]'):
        m.step({'a': STRAIGHT})
    with pytest.raises(ValueError, match=r'gaits\[b\].*0\.\.127'):
        m.step({'b': 200})
    with pytest.raises(ValueError, match=r'gaits\[b\] = 40 \(turn 8 at speed 1\).*no speed axis'):
        m.step({'b': 40})
    m.step({'b': STRAIGHT})
    assert m.b.y == 15.0 and m.a.x == 15.0


def test_step_after_the_end_is_refused():
    m = ArenaModel(ArenaConfig(max_steps=1), None, chromosome([]), chromosome([]))
    m.step()
    with pytest.raises(RuntimeError):
        m.step()
    m.reset()
    assert m.steps == 0 and not m.finished


def test_a_gene_turn_of_40_is_refused_naming_the_field():
    bad = chromosome([(STRAIGHT, 3)])
    bad[genes.PUSH, 2, genes.TURN] = 40
    with pytest.raises(ValueError, match=r'genes_b\[push\]\[2\]\.turn = 40 is out of range'):
        run_trial(chromosome([]), bad)


def test_nan_start_pose_is_refused_naming_the_field():
    with pytest.raises(ValueError, match=r'start_b\.y must be a finite number'):
        ArenaConfig(start_b=(5.0, float('nan'), 0.0))
    with pytest.raises(ValueError, match=r'start_a\.heading'):
        ArenaConfig(start_a=(5.0, 5.0, float('inf')))


@pytest.mark.parametrize('kwargs, field', [
    ({'start_a': (300.0, 5.0, 0.0)}, r'start_a\.x = 300\.0 is outside the arena'),
    ({'start_a': (125.0, 120.0, 0.0)}, r'start_a .* inside the box'),
    ({'start_b': (5.0, 10.0)}, r'start_b must have 3 values'),
    ({'max_steps': 0}, r'max_steps = 0 is out of range'),
    ({'max_steps': 2.5}, r'max_steps must be an integer'),
    ({'box_size': 300.0}, r'box_size'),
    ({'arena_size': -1.0}, r'arena_size'),
    ({'box_start': (125.0, float('nan'))}, r'box_start\.y'),
])
def test_bad_arena_config_is_refused_naming_the_field(kwargs, field):
    with pytest.raises(ValueError, match=field):
        ArenaConfig(**kwargs)


def test_arena_config_from_dict_refuses_unknown_keys():
    assert ArenaConfig.from_dict({'max_steps': 50}).max_steps == 50
    with pytest.raises(ValueError, match=r'arena\.box_colour is not a known key'):
        ArenaConfig.from_dict({'box_colour': 'brown'})


def test_stage_rules_are_enforced():
    c = chromosome([])
    with pytest.raises(ValueError, match='stage 1 runs exactly one robot'):
        ArenaModel(None, None, c, c, stage=1)
    with pytest.raises(ValueError, match='stage 2 needs both'):
        run_trial(c, None)
    with pytest.raises(ValueError, match='stage'):
        ArenaModel(None, None, c, c, stage=3)


def test_record_gives_the_per_step_trajectory():
    a = chromosome([(STRAIGHT, 3), (1, 2)])
    result = run_trial(a, a, record=True)
    tr = result.trajectory
    assert tr.steps == result.steps > 2
    assert len(tr.box_x) == len(tr.robots['a'].x) == len(tr.snapshots) == result.steps + 1
    assert (tr.robots['a'].x[0], tr.robots['a'].y[0]) == (10.0, 5.0)
    assert tr.robots['b'].x[-1] == result.final.b.x
    assert tr.snapshots[-1].finished
