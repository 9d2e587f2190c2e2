"""The gait table's terms beyond the paper's two columns, each by its rule on hand-placed
robots: the sideways drift (lateral), the first cycle from rest, the first cycle after another
gait (transitions, and the rule for the pairs not measured), and the stand-still cycle that
settles the legs. A table without them is the paper's two-column table, exactly."""
import math

import numpy as np
import pytest
import yaml

from servobot_sim import arena_config, gait_tables, genes
from servobot_sim.batch import BatchEvaluator
from servobot_sim.model import ArenaModel
from servobot_testing.tables import full_table

STRAIGHT = genes.TURN_STRAIGHT
IDEAL = gait_tables.load_gait_table('ideal')
CLASSIC = arena_config.ArenaConfig(**arena_config.preset_options('classic'))
# robot A alone in the open, heading +x: no box, no wall, no partner in reach
OPEN = arena_config.ArenaConfig(**arena_config.preset_options('classic'),
                                start_a=(40.0, 60.0, 0.0))


def table(rows=None, transitions=None):
    """The ideal table with `rows` {gait: {key: value}} merged into its rows."""
    out = []
    for g in range(1, genes.TURN_MAX + 1):
        row = {'gait': g, 'distance': float(IDEAL.distance[g]), 'turn': float(IDEAL.turn[g])}
        row.update((rows or {}).get(g, {}))
        out.append(row)
    return gait_tables.GaitTable.from_rows(out, source='test', transitions=transitions)


def lateral_rows(value=0.0, **gaits):
    return {g: {'lateral': gaits.get(f'g{g}', value)} for g in range(1, genes.TURN_MAX + 1)}


def first_rows(**gaits):
    """first_* of every gait: its steady cycle, or (d, t, l) given as g<N>=(...)."""
    out = {}
    for g in range(1, genes.TURN_MAX + 1):
        d, t, lat = gaits.get(f'g{g}', (float(IDEAL.distance[g]), float(IDEAL.turn[g]), 0.0))
        out[g] = {'first_distance': d, 'first_turn': t, 'first_lateral': lat}
    return out


def walk(tbl, gaits, config=OPEN):
    """Robot A alone walks `gaits` (one per cycle); its poses (x, y, heading) after each."""
    m = ArenaModel(config, tbl, stage=1, present=('a',))
    out = []
    for g in gaits:
        m.step({'a': g})
        out.append((m.a.x, m.a.y, m.a.heading))
    return out


def test_lateral_moves_the_robot_sideways_of_its_mean_heading():
    lat = 0.8
    tbl = table(lateral_rows(g16=lat, g8=-0.5))
    (x, y, h), = walk(tbl, [STRAIGHT])
    d, t = IDEAL.distance[STRAIGHT], IDEAL.turn[STRAIGHT]
    assert t == 0.0
    assert (x, y, h) == pytest.approx((40.0 + d, 60.0 + lat, 0.0), abs=1e-12)
    # a turning gait: sideways of the mean heading (half its turn), to the right for -0.5
    (x, y, h), = walk(tbl, [8])
    mid = math.radians(IDEAL.turn[8]) / 2.0
    d = IDEAL.distance[8]
    assert x == pytest.approx(40.0 + d * math.cos(mid) + 0.5 * math.sin(mid), abs=1e-12)
    assert y == pytest.approx(60.0 + d * math.sin(mid) - 0.5 * math.cos(mid), abs=1e-12)
    assert h == pytest.approx(2 * mid, abs=1e-12)


def test_the_first_cycle_from_rest_is_its_own_and_the_next_are_steady():
    tbl = table(first_rows(g16=(3.0, 10.0, 0.5)))
    poses = walk(tbl, [STRAIGHT] * 3)
    turn = math.radians(10.0)
    x1 = 40.0 + 3.0 * math.cos(turn / 2) - 0.5 * math.sin(turn / 2)
    y1 = 60.0 + 3.0 * math.sin(turn / 2) + 0.5 * math.cos(turn / 2)
    assert poses[0] == pytest.approx((x1, y1, turn), abs=1e-12)
    d = IDEAL.distance[STRAIGHT]          # then steady: straight on along the new heading
    assert poses[1] == pytest.approx((x1 + d * math.cos(turn), y1 + d * math.sin(turn), turn),
                                     abs=1e-12)
    assert poses[2][2] == pytest.approx(turn, abs=1e-12)


def test_a_stand_still_cycle_brings_the_robot_back_to_rest():
    """After a stand-still cycle the legs are at rest: the next gait starts as from rest."""
    tbl = table(first_rows(g16=(3.0, 10.0, 0.0)))
    poses = walk(tbl, [STRAIGHT, STRAIGHT, 0, STRAIGHT])
    turn = math.radians(10.0)
    assert poses[2] == pytest.approx(poses[1], abs=1e-12)   # no settle measured: stands
    assert poses[3][2] == pytest.approx(2 * turn, abs=1e-12)


def test_a_measured_transition_is_the_first_cycle_after_that_gait():
    moved = {'from': STRAIGHT, 'to': 8, 'distance': 2.0, 'turn': -4.0, 'lateral': 0.3}
    tbl = table(transitions=[moved])
    poses = walk(tbl, [STRAIGHT, 8, 8])
    x0, y0, _ = poses[0]
    turn = math.radians(-4.0)
    assert poses[1] == pytest.approx((x0 + 2.0 * math.cos(turn / 2) - 0.3 * math.sin(turn / 2),
                                      y0 + 2.0 * math.sin(turn / 2) + 0.3 * math.cos(turn / 2),
                                      turn), abs=1e-12)
    steady = math.radians(IDEAL.turn[8])
    assert poses[2][2] == pytest.approx(turn + steady, abs=1e-12)
    # ... only after that gait: gait 8 right after gait 1 (not measured, no other node) is
    # interpolated between 16 and 8 itself, and from rest it is steady (no first_* rows)
    assert walk(tbl, [8])[0][2] == pytest.approx(steady, abs=1e-12)


def test_pairs_not_measured_interpolate_in_the_previous_gait():
    """Linear in the previous gait's index between the measured ones and the gait itself (a
    gait after itself is steady), held at the end nodes."""
    steady = np.array(IDEAL.steady(8))
    after_1 = steady + (0.6, -6.0, 0.9)
    after_31 = steady + (-0.3, 9.0, -0.6)
    tbl = table(transitions=[
        {'from': 1, 'to': 8, 'distance': after_1[0], 'turn': after_1[1], 'lateral': after_1[2]},
        {'from': 31, 'to': 8, 'distance': after_31[0], 'turn': after_31[1],
         'lateral': after_31[2]}])
    deltas = tbl.transition_deltas()
    assert deltas[1, 8] == pytest.approx((0.6, -6.0, 0.9))
    assert deltas[4, 8] == pytest.approx(np.array((0.6, -6.0, 0.9)) * 4 / 7)   # 1 .. 8 (0)
    assert deltas[8, 8] == pytest.approx((0.0, 0.0, 0.0))
    assert deltas[16, 8] == pytest.approx(np.array((-0.3, 9.0, -0.6)) * 8 / 23)
    assert deltas[31, 8] == pytest.approx((-0.3, 9.0, -0.6))
    assert not deltas[:, 9].any() and not deltas[0].any()   # nothing measured: steady
    assert tbl.first_cycle(16, 8) == pytest.approx(tuple(steady + deltas[16, 8]))


def test_the_stand_still_cycle_after_walking_settles_as_measured():
    settle = {'from': STRAIGHT, 'to': 0, 'distance': -0.5, 'turn': 3.0, 'lateral': 0.2}
    poses = walk(table(transitions=[settle]), [STRAIGHT, 0, 0])
    x0, y0, _ = poses[0]
    turn = math.radians(3.0)
    assert poses[1] == pytest.approx((x0 - 0.5 * math.cos(turn / 2) - 0.2 * math.sin(turn / 2),
                                      y0 - 0.5 * math.sin(turn / 2) + 0.2 * math.cos(turn / 2),
                                      turn), abs=1e-12)
    assert poses[2] == pytest.approx(poses[1], abs=1e-12)   # a second stand-still stands


def test_a_full_table_round_trips_its_file_and_names_its_terms():
    full = full_table(IDEAL, seed=5)
    assert full.terms == gait_tables.TERMS
    again = gait_tables.GaitTable.from_dict(yaml.safe_load(yaml.safe_dump(full.to_dict())))
    assert again == full and again.sha256 == full.sha256
    two = full.with_terms()
    assert two.terms == () and 'lateral' not in two.to_dict()['gaits'][0]
    assert full.with_terms('first').terms == ('first',)
    assert two != full and full.with_terms(*gait_tables.TERMS) == full
    with pytest.raises(ValueError, match="term 'speed' is not one of lateral, first"):
        full.with_terms('speed')


def test_a_table_without_the_terms_gives_exactly_the_two_column_results(rng=None):
    """The full table reduced to two columns, and the same two columns written without the
    terms, give bit-identical trials, with and without noise (lateral noise takes bits of its
    own, so the distance and turn draws are today's)."""
    rng = np.random.default_rng(7)
    full = full_table(IDEAL, seed=3)
    plain = gait_tables.GaitTable.from_rows(
        [{'gait': g, 'distance': float(IDEAL.distance[g]), 'turn': float(IDEAL.turn[g]),
          'distance_sd': 0.12, 'turn_sd': 0.5, 'cycles': 12} for g in range(1, 32)])
    genes_a = rng.integers(0, [32, 32], size=(300, 2, 9, 2), dtype=np.uint8)
    genes_b = rng.integers(0, [32, 32], size=(300, 2, 9, 2), dtype=np.uint8)
    for noise in (0.0, 1.0):
        config = arena_config.ArenaConfig(**{**arena_config.preset_options('paper'),
                                             'execution_noise': noise})
        want = BatchEvaluator(config, plain).run(genes_a, genes_b, noise_key=(4, 1, 2))
        reduced = full.with_terms()
        reduced = gait_tables.GaitTable(reduced.distance, reduced.turn, '', reduced.distance_sd,
                                        reduced.turn_sd, reduced.cycles)
        got = BatchEvaluator(config, reduced).run(genes_a, genes_b, noise_key=(4, 1, 2))
        assert np.array_equal(got.state, want.state) and np.array_equal(got.steps, want.steps)
        with_terms = BatchEvaluator(config, full).run(genes_a, genes_b, noise_key=(4, 1, 2))
        assert (with_terms.state != want.state).any(axis=1).mean() > 0.9   # the terms act


@pytest.mark.parametrize('rows, transitions, message', [
    ({3: {'lateral': 0.1}}, None, r'gaits\[2\]: lateral is on some rows but not on others'),
    ({1: {'first_distance': 1.0, 'first_turn': 0.0}}, None,
     r'gaits\[0\]\.first_lateral is missing'),
    ({g: {'lateral': 60 if g == 2 else 0} for g in range(1, 32)}, None,
     r'gaits\[1\]\.lateral = 60\.0 is out of range -50\.\.50'),
    ({}, [{'from': 0, 'to': 3, 'distance': 1, 'turn': 0, 'lateral': 0}],
     r'transitions\[0->3\]\.from = 0 is out of range 1\.\.31 \(the first cycle from rest'),
    ({}, [{'from': 3, 'to': 3, 'distance': 1, 'turn': 0, 'lateral': 0}],
     r'transitions\[3->3\]: from and to are the same gait'),
    ({}, [{'from': 3, 'to': 4, 'distance': 1, 'turn': 0}],
     r'transitions\[0\]\.lateral is missing'),
    ({}, [{'from': 3, 'to': 4, 'distance': 1, 'turn': 0, 'lateral': 0, 'speed': 1}],
     r'transitions\[0\]\.speed is not a known key'),
    ({}, [{'from': 3, 'to': 4, 'distance': -1, 'turn': 0, 'lateral': 0}],
     r'transitions\[3->4\] distance = -1\.0 is out of range 0\.\.50'),
    ({}, [{'from': 3, 'to': 4, 'distance': 1, 'turn': 0, 'lateral': 0}] * 2,
     r'transitions\[1\]: the transition 3 -> 4 is listed twice'),
    ({}, [{'from': 'x', 'to': 4, 'distance': 1, 'turn': 0, 'lateral': 0},
          {'from': 3, 'to': 4, 'distance': 1, 'turn': 0, 'lateral': 0}],
     r"transitions\[x->4\]\.from = 'x' is out of range 1\.\.31"),
    ({}, {'from': 3}, r'transitions must be a list of'),
])
def test_bad_terms_are_refused_naming_the_field(rows, transitions, message):
    """rows: {gait: keys merged into the ideal table's row}."""
    with pytest.raises(ValueError, match=message):
        table(rows, transitions)
