"""Each model option's rule on a hand-placed arena, the presets, and option validation."""
import dataclasses
import math

import numpy as np
import pytest

from servobot_sim import arena_config, execution_noise, gait_tables, genes
from servobot_sim.arena_config import ArenaConfig
from servobot_sim.model import ArenaModel

STRAIGHT = genes.TURN_STRAIGHT
UP, RIGHT = math.pi / 2, 0.0
CLASSIC = ArenaConfig(**arena_config.preset_options('classic'))
IDEAL = gait_tables.load_gait_table('ideal')


def arena(stage=1, present=('a',), table=None, **options):
    """A gait-command arena (robots without genes) of the classic rules plus `options`, on the
    ideal table unless given."""
    config = dataclasses.replace(CLASSIC, **options)
    return ArenaModel(config, IDEAL if table is None else table, stage=stage,
                      present=present if stage == 1 else None)


def both(**options):
    return arena(stage=2, **options)


# ---------------------------------------------------------------- presets and validation

def test_classic_is_every_option_off_and_the_default_is_the_default_preset():
    assert arena_config.ARENA_PRESETS['classic'] == {
        n: o.off for n, o in arena_config.OPTIONS.items()}
    assert CLASSIC.preset == 'classic' and CLASSIC.contact_rules == (0.0, 1.0, 0.0, 0.0, 0.0,
                                                                     0.0)
    assert arena_config.DEFAULT_ARENA in arena_config.ARENA_PRESETS
    assert ArenaConfig().options() == arena_config.preset_options(arena_config.DEFAULT_ARENA)
    assert ArenaConfig().preset == arena_config.DEFAULT_ARENA
    assert arena_config.preset_options('') == arena_config.preset_options('default') == \
        arena_config.preset_options(arena_config.DEFAULT_ARENA)
    assert dataclasses.replace(CLASSIC, box_load=0.3).preset == 'custom'


@pytest.mark.parametrize('options, message', [
    ({'oblique_threshold': 95.0}, r'oblique_threshold = 95 is out of range 0\.\.90'),
    ({'oblique_threshold': float('nan')}, r'oblique_threshold must be a finite number'),
    ({'contact_turn': -1.0}, r'contact_turn = -1 is out of range 0\.\.90'),
    ({'face_friction': 11.0}, r'face_friction = 11 is out of range 0\.\.10'),
    ({'pusher_pace': 'fast'}, r"pusher_pace = 'fast' is not one of free, held"),
    ({'box_load': 1.0}, r'box_load = 1 is out of range 0\.\.1 \(exclusive\)'),
    ({'execution_noise': -0.5}, r'execution_noise = -0\.5 is out of range 0\.\.10'),
    ({'box_load': True}, r'box_load must be a finite number'),
])
def test_a_bad_option_is_refused_naming_it_and_its_range(options, message):
    with pytest.raises(ValueError, match=message):
        ArenaConfig(**options)


def test_arena_specs_by_preset_file_or_mapping(tmp_path):
    assert arena_config.arena_options('classic') == arena_config.ARENA_PRESETS['classic']
    path = tmp_path / 'arena.yaml'
    path.write_text('description: steep pushes slide\npreset: classic\n'
                    'oblique_threshold: 45\nbox_load: 0.25\n')
    options = arena_config.arena_options(str(path))
    assert options == {**arena_config.ARENA_PRESETS['classic'], 'oblique_threshold': 45.0,
                       'box_load': 0.25}
    config = ArenaConfig.from_dict({'preset': 'classic', 'face_friction': 0.5, 'max_steps': 50})
    assert config.face_friction == 0.5 and config.max_steps == 50
    path.write_text('preset: classic\nbox_laod: 0.3\n')
    with pytest.raises(ValueError, match=r'arena \(.*arena\.yaml\)\.box_laod is not a known key'):
        arena_config.arena_options(str(path))
    path.write_text('box_load: 2\n')
    with pytest.raises(ValueError, match=r'box_load = 2 is out of range'):
        arena_config.arena_options(str(path), field='evaluator.arena')
    with pytest.raises(ValueError, match=r"evaluator\.arena = 'paperish' is neither a preset"):
        arena_config.arena_options('paperish', field='evaluator.arena')
    with pytest.raises(ValueError, match=r"arena\.preset = 'nope' is not a preset"):
        ArenaConfig.from_dict({'preset': 'nope'})
    with pytest.raises(ValueError, match=r'arena\.box_load = 3 is out of range'):
        ArenaConfig.from_dict({'box_load': 3.0})


# ---------------------------------------------------------------- oblique pushes

def oblique_pusher(threshold):
    """A on the box's bottom face walking 70 degrees from its normal (20 degrees above +x)."""
    m = arena(oblique_threshold=threshold)
    m.place_robot('a', 120.0, 115.5, math.radians(20))
    return m


def test_a_walk_more_oblique_than_the_threshold_slides_along_the_face(table):
    d = table.distance[STRAIGHT]
    m = oblique_pusher(60.0)
    hx = m.a.hx
    m.step({'a': STRAIGHT})
    assert (m.box_x, m.box_y) == (125.0, 125.0)           # no push
    assert not m.a.pushing and m.a.box_contact             # but it touched the box
    assert m.a.y == 116.0 and m.a.x == 120.0 + d * hx      # held on the face, slid along it
    assert m.a.endurance == 0
    m.step({'a': STRAIGHT})
    assert not m.a.pushing and m.box_y == 125.0


@pytest.mark.parametrize('threshold', [80.0, 90.0])
def test_a_walk_within_the_threshold_pushes(threshold):
    m = oblique_pusher(threshold)
    m.step({'a': STRAIGHT})
    assert m.a.pushing and m.box_y > 125.0 and m.a.endurance == 1


def test_the_threshold_is_measured_from_the_face_normal_at_the_boundary():
    # a walk exactly 45 degrees from the normal pushes with threshold 45 and 46, not 44
    for threshold, pushes in ((44.0, False), (45.5, True)):
        m = arena(oblique_threshold=threshold)
        m.place_robot('a', 120.0, 114.0, math.radians(45))
        m.step({'a': STRAIGHT})
        assert m.a.pushing == pushes and m.a.box_contact


# ---------------------------------------------------------------- contact turn

def test_a_pushing_robot_is_turned_toward_the_face_normal(table):
    m = arena(contact_turn=10.0)
    m.place_robot('a', 122.0, 116.0, math.radians(60))   # 30 degrees right of the normal
    m.step({'a': STRAIGHT})
    assert m.a.pushing
    assert math.degrees(m.a.heading) == pytest.approx(70.0, abs=1e-9)
    m.step({'a': STRAIGHT})
    assert math.degrees(m.a.heading) == pytest.approx(80.0, abs=1e-9)
    m.step({'a': STRAIGHT})
    assert (m.a.hx, m.a.hy) == (0.0, 1.0)               # within 10 degrees: onto the normal
    mirrored = arena(contact_turn=10.0)
    mirrored.place_robot('a', 128.0, 116.0, math.radians(120))
    mirrored.step({'a': STRAIGHT})
    assert math.degrees(mirrored.a.heading) == pytest.approx(110.0, abs=1e-9)


def test_without_contact_the_heading_follows_the_gait_only(table):
    m = arena(contact_turn=10.0)
    m.place_robot('a', 60.0, 60.0, math.radians(60))
    m.step({'a': STRAIGHT})
    assert math.degrees(m.a.heading) == pytest.approx(60.0, abs=1e-12)


# ---------------------------------------------------------------- face friction

def test_friction_drags_a_pusher_with_the_face_its_partner_moves():
    # A pushes the bottom face straight up, B the left face straight right: the box moves
    # (5, 5). Without friction the box slides past both and their final places come within 6,
    # so the joint push is cancelled (classic). With friction each is dragged along its face.
    for friction, shift, joint in ((0.0, 0.0, 0), (0.5, 2.5, 1), (1.0, 5.0, 1), (3.0, 5.0, 1)):
        m = both(face_friction=friction)
        m.place_robot('a', 125.0, 116.0, UP)
        m.place_robot('b', 116.0, 125.0, RIGHT)
        m.step({'a': STRAIGHT, 'b': STRAIGHT})
        assert m.joint_pushes == joint, friction
        if joint:
            assert (m.box_x, m.box_y) == (130.0, 130.0)
            assert (m.a.x, m.a.y) == (125.0 + shift, 121.0)
            assert (m.b.x, m.b.y) == (121.0, 125.0 + shift)


def test_friction_holds_back_a_lone_pushers_slide(table):
    d = table.distance[STRAIGHT]
    free, rough = arena(), arena(face_friction=0.3)
    for m in (free, rough):
        m.place_robot('a', 120.0, 116.0, math.radians(60))   # on the face: all of it in contact
        m.step({'a': STRAIGHT})
        assert m.a.pushing
    force = d * math.sin(math.radians(60))
    assert rough.box_y == free.box_y == pytest.approx(125.0 + force, abs=1e-12)
    slide = d * math.cos(math.radians(60))
    assert free.a.x == pytest.approx(120.0 + slide, abs=1e-12)
    assert rough.a.x == pytest.approx(120.0 + slide - 0.3 * force, abs=1e-12)


# ---------------------------------------------------------------- pusher pace

def test_a_held_stride_keeps_a_tired_pusher_at_the_boxs_pace(table):
    d = table.distance[STRAIGHT]
    free, held = arena(), arena(pusher_pace='held')
    for m in (free, held):
        m.place_robot('a', 120.0, 116.0, math.radians(60))
        m.step({'a': STRAIGHT})                  # E = 0: the box follows the whole walk
    assert held.a.x == pytest.approx(free.a.x, abs=1e-12)
    slid = {}
    for name, m in (('free', free), ('held', held)):
        x = m.a.x
        m.step({'a': STRAIGHT})                  # E = 1: the box moves half the push
        slid[name] = m.a.x - x
    slide = d * math.cos(math.radians(60))
    assert slid['free'] == pytest.approx(slide, abs=1e-12)
    assert slid['held'] == pytest.approx(slide / 2, abs=1e-12)
    assert held.box_y == free.box_y


# ---------------------------------------------------------------- box load

def test_a_loaded_box_moves_less_than_its_pushers_walk(table):
    d = table.distance[STRAIGHT]
    load = 0.4
    lone = arena(box_load=load)
    lone.place_robot('a', 125.0, 116.0, UP)
    lone.step({'a': STRAIGHT})
    assert lone.box_y == pytest.approx(125.0 + d * (1 - load), abs=1e-12)
    assert lone.a.y == lone.box_y - 9.0          # the pusher stays on the face
    lone.step({'a': STRAIGHT})                   # E = 1 halves it again
    assert lone.box_y - 125.0 == pytest.approx(d * (1 - load) * 1.5, abs=1e-12)

    same = both(box_load=load)                   # two on one face share the friction
    same.place_robot('a', 121.0, 116.0, UP)
    same.place_robot('b', 129.0, 116.0, UP)
    same.step({'a': STRAIGHT, 'b': STRAIGHT})
    assert same.joint_pushes == 1
    assert same.box_y == pytest.approx(125.0 + d * (1 - load / 2), abs=1e-12)

    corner = both(box_load=load, face_friction=1.0)   # perpendicular faces
    corner.place_robot('a', 125.0, 116.0, UP)
    corner.place_robot('b', 116.0, 125.0, RIGHT)
    corner.step({'a': STRAIGHT, 'b': STRAIGHT})
    each = d * (1 - load / math.sqrt(2))
    assert corner.joint_pushes == 1
    assert (corner.box_x, corner.box_y) == (pytest.approx(125.0 + each, abs=1e-12),
                                            pytest.approx(125.0 + each, abs=1e-12))


def test_a_slow_partner_shares_a_loaded_boxs_friction():
    # Classic: on one face the larger push moves the box. With a load, a partner 2 units
    # short still shares the friction while it keeps up with the box.
    pushes = {}
    for load in (0.0, 0.6):
        m = both(box_load=load)
        m.place_robot('a', 121.0, 116.0, UP)      # F = 5
        m.place_robot('b', 129.0, 114.0, UP)      # F = 3
        m.step({'a': STRAIGHT, 'b': STRAIGHT})
        pushes[load] = m.box_y - 125.0
    assert pushes[0.0] == 5.0
    assert pushes[0.6] == pytest.approx((2 - 0.6) * 5 * 3 / 8, abs=1e-12)   # > 5 * 0.4


# ---------------------------------------------------------------- execution noise

def straight_steps(table, noise, n, key=(3, 2, 9, 1)):
    """n gait cycles of gait 16 from the arena's middle: (distance, turn in degrees) each."""
    config = dataclasses.replace(CLASSIC, execution_noise=noise, max_steps=n)
    m = ArenaModel(config, table, stage=1, present=('a',), noise_key=key)
    out = []
    for _ in range(n):
        m.place_robot('a', 60.0, 60.0, 0.0)
        m.step({'a': STRAIGHT})
        out.append((math.hypot(m.a.x - 60.0, m.a.y - 60.0), math.degrees(m.a.heading)))
    return np.array(out)


def test_noise_spreads_each_gait_cycle_by_the_tables_measured_spread(spread_tables):
    table = spread_tables[0]          # distance_sd 0.25, turn_sd 1.5 on every gait
    steps = straight_steps(table, 1.0, 4000)
    distance, turn = steps[:, 0], steps[:, 1]
    assert distance.mean() == pytest.approx(5.0, abs=0.02)
    assert distance.std() == pytest.approx(0.25, rel=0.06)
    assert turn.mean() == pytest.approx(0.0, abs=0.1)
    assert turn.std() == pytest.approx(1.5, rel=0.06)
    assert abs(np.corrcoef(distance, turn)[0, 1]) < 0.06            # independent draws
    assert abs(np.corrcoef(distance[1:], distance[:-1])[0, 1]) < 0.06
    double = straight_steps(table, 2.0, 2000)
    assert double[:, 1].std() == pytest.approx(3.0, rel=0.08)       # the scale multiplies it
    # the quantised levels have exactly the documented spread
    levels, _, _, _ = table.motion_levels(1.0)
    assert levels.shape == (32, execution_noise.NOISE_LEVELS)
    assert levels[STRAIGHT].std() == pytest.approx(0.25, rel=1e-9)
    assert set(levels[0]) == {0.0}                                   # standing still is exact


def test_noise_is_keyed_on_seed_generation_and_trial(spread_tables):
    table = spread_tables[0]
    a = straight_steps(table, 1.0, 50)
    assert np.array_equal(a, straight_steps(table, 1.0, 50))
    for other in ((4, 2, 9, 1), (3, 1, 9, 1), (3, 2, 10, 1), (3, 2, 9, 2)):
        assert not np.array_equal(a, straight_steps(table, 1.0, 50, key=other))


def test_noise_off_or_without_a_spread_is_the_exact_table(table, spread_tables):
    exact = straight_steps(table, 0.0, 20)
    assert set(exact[:, 0]) == {5.0} and set(exact[:, 1]) == {0.0}
    assert np.array_equal(straight_steps(spread_tables[0], 0.0, 20), exact)
    assert np.array_equal(straight_steps(table, 1.0, 20), exact)   # the ideal table has no spread
    assert not ArenaModel(dataclasses.replace(CLASSIC, execution_noise=1.0), table).noisy


def test_each_robot_walks_by_its_own_table(table, spread_tables):
    drift = spread_tables[1]           # turns 0.15 degrees more to the left
    m = ArenaModel(CLASSIC, (table, drift), stage=2)
    m.place_robot('a', 60.0, 60.0, 0.0)
    m.place_robot('b', 60.0, 160.0, 0.0)
    m.step({'a': STRAIGHT, 'b': STRAIGHT})
    assert m.a.heading == 0.0
    assert math.degrees(m.b.heading) == pytest.approx(0.15, abs=1e-9)
    assert m.tables == (table, drift) and m.table is table
    with pytest.raises(ValueError, match='one per robot'):
        ArenaModel(CLASSIC, (table, table, table))


def test_noise_keys_are_validated():
    with pytest.raises(ValueError, match=r'noise_key\.trial must be an integer in 0\.\.'):
        ArenaModel(CLASSIC, noise_key=(1, 2, 3, -1))
    with pytest.raises(ValueError, match=r'noise_key must be \(seed, stream, generation'):
        ArenaModel(CLASSIC, noise_key=(1, 2))


def test_arena_description_must_be_a_string(tmp_path):
    path = tmp_path / 'arena.yaml'
    path.write_text('description: 5\npreset: classic\n')
    with pytest.raises(ValueError, match=r'arena \(.*arena\.yaml\)\.description must be a '
                                         r'string, got 5'):
        arena_config.arena_options(str(path))
    with pytest.raises(ValueError, match=r'evaluator\.arena\.description must be a string'):
        arena_config.arena_options_from_dict({'description': ['x']}, 'evaluator.arena')
    path.write_text('description:\npreset: classic\n')
    assert arena_config.arena_options(str(path)) == arena_config.ARENA_PRESETS['classic']
