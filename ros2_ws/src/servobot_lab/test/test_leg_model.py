"""The leg-level ServoBot: its YAML, its physics, and what the bridge's own frames make it do."""
import copy
import dataclasses
import math
import pathlib

import numpy as np
import pytest
import yaml

from servobot_bridge import frames
from servobot_lab import leg_model
from servobot_sim import genes

CONFIG = pathlib.Path(__file__).resolve().parent.parent / 'config' / leg_model.CONFIG_FILE
PULSE = 0.025
CYCLES = 6          # per measurement; the first two are dropped (legs start from rest)


@pytest.fixture(scope='module')
def config():
    return leg_model.load_model_config(CONFIG)


@pytest.fixture(scope='module')
def table():
    return frames.load_gait_table()


@pytest.fixture()
def doc():
    return yaml.safe_load(CONFIG.read_text())


def steady(params, table, gait, cycles=CYCLES):
    """Per-cycle (distance along the mean heading, turn in degrees) of the steady cycles."""
    model = leg_model.LegModel(params, rest=table.stand_still)
    poses = model.walk(list(table.cycle(gait)) * cycles, PULSE)
    ends = np.vstack([[0.0, 0.0, 0.0], poses[28::29]])
    out = []
    for a, b in zip(ends[2:], ends[3:]):
        turn = b[2] - a[2]
        mid = a[2] + turn / 2
        out.append(((b[0] - a[0]) * math.cos(mid) + (b[1] - a[1]) * math.sin(mid),
                    math.degrees(turn)))
    return np.array(out)


def mean_turns(params, table):
    return {g: float(steady(params, table, g)[:, 1].mean()) for g in range(32)}


@pytest.fixture(scope='module')
def nominal(config):
    return leg_model.robot_params(config, 'a', deviations=False)


@pytest.fixture(scope='module')
def nominal_turns(nominal, table):
    return mean_turns(nominal, table)


# --- the YAML

def test_shipped_config_is_valid_and_sized_like_a_servobot(config):
    assert config.travel == 90.0 and 0.15 <= config.seconds_per_60deg <= 0.25
    # adjacent feet never meet: the collision rule the YAML states
    assert 2 * config.leg_reach * math.sin(math.radians(config.travel / 2)) < config.hip_spacing
    assert config.seeds == {'a': 1, 'b': 2}
    assert leg_model.load_model_config().seeds == config.seeds   # the installed copy


@pytest.mark.parametrize('edit, message', [
    (lambda d: d.update(wheels=4), "unknown section 'wheels'"),
    (lambda d: d.pop('feet'), "missing section 'feet'"),
    (lambda d: d['servos'].update(speed=1), r'unknown key servos.speed \(allowed: travel, '
                                            r'seconds_per_60deg\)'),
    (lambda d: d['servos'].pop('travel'), 'missing key servos.travel'),
    (lambda d: d['servos'].update(seconds_per_60deg=0.0), r'servos.seconds_per_60deg = 0 is '
                                                          r'out of range 0.05..1'),
    (lambda d: d['feet'].update(friction='high'), r'feet.friction must be a finite number in '
                                                  r'0.05..2'),
    (lambda d: d['legs'].update(lift=float('nan')), 'legs.lift must be a finite number'),
    (lambda d: d['body'].update(mass=True), 'body.mass must be a finite number'),
    (lambda d: d['geometry'].update(leg_reach=7.0), 'geometry.leg_reach = 7: adjacent feet '
                                                    'would collide'),
    (lambda d: d['robots'].update(c={'seed': 3}), r'unknown robot robots.c'),
    (lambda d: d['robots'].update(a={'seed': -1}), r'robots.a.seed must be an integer'),
    (lambda d: d['robots'].pop('b'), 'missing robot robots.b'),
    (lambda d: d['model'].update(substep=1.0), r'model.substep = 1 is out of range'),
])
def test_bad_config_is_refused_naming_the_key(doc, edit, message):
    bad = copy.deepcopy(doc)
    edit(bad)
    with pytest.raises(ValueError, match=message):
        leg_model.ModelConfig.from_dict(bad)


def test_config_file_errors(tmp_path):
    path = tmp_path / 'robot.yaml'
    path.write_text('geometry: [\n')
    with pytest.raises(ValueError, match='robot.yaml: not valid YAML'):
        leg_model.load_model_config(path)
    with pytest.raises(ValueError, match='cannot read'):
        leg_model.load_model_config(tmp_path / 'missing.yaml')


def test_robot_params_refuse_bad_robots(config):
    with pytest.raises(ValueError, match="robot must be 'a', 'b' or an integer seed"):
        leg_model.robot_params(config, 'c')
    with pytest.raises(ValueError, match='robot seed must be an integer'):
        leg_model.robot_params(config, 2.5)
    with pytest.raises(ValueError, match='pose.x must be a finite number'):
        leg_model.LegModel(leg_model.robot_params(config, 'a'), pose=(math.nan, 0, 0))


# --- physics

def test_servos_slew_at_their_rate_and_a_longer_pulse_moves_them_further(nominal, table):
    model = leg_model.LegModel(nominal, rest=table.stand_still)
    rate = 60.0 / nominal.config.seconds_per_60deg
    before = model.state.copy()
    lift_b = table.base_cycle[0]   # tripod B lifts, both tripods' horizontals reverse
    model.pulse(lift_b, PULSE)
    moved = model.state[leg_model.PSI:leg_model.PSI + 6] - before[leg_model.PSI:
                                                                 leg_model.PSI + 6]
    for leg in range(6):
        lifted = bool(lift_b & frames.servo_mask(leg, frames.VERTICAL))
        assert moved[leg] == pytest.approx(rate * PULSE if lifted else 0.0, abs=1e-9)
    again = leg_model.LegModel(nominal, rest=table.stand_still)
    again.pulse(lift_b, 0.045)   # a pulse held through a missed window lasts longer
    longer = again.state[leg_model.PSI:leg_model.PSI + 6] - before[leg_model.PSI:
                                                                   leg_model.PSI + 6]
    assert longer.max() == pytest.approx(rate * 0.045)
    # a servo stops at its end
    for _ in range(40):
        again.pulse(lift_b, PULSE)
    assert again.state[leg_model.PSI:leg_model.PSI + 6].max() == pytest.approx(90.0)


def test_a_lifted_foot_carries_nothing_and_the_feet_carry_the_weight(nominal, table):
    model = leg_model.LegModel(nominal, rest=table.stand_still)
    loads = np.empty(6)
    leg_model._loads(model.state, nominal.legs, nominal.scalars, loads)
    assert loads.sum() == pytest.approx(nominal.config.weight)
    assert (loads > 0).all()   # at rest all six feet stand
    for _ in range(6):
        model.pulse(table.base_cycle[0], PULSE)
    leg_model._loads(model.state, nominal.legs, nominal.scalars, loads)
    lifted = [leg for leg in range(6) if table.base_cycle[0] & frames.servo_mask(leg, 0)]
    assert lifted == [1, 2, 5]
    assert all(loads[leg] == 0.0 for leg in lifted)
    assert loads.sum() == pytest.approx(nominal.config.weight)


def test_standing_still_from_rest_does_not_move(config, table):
    for deviations in (False, True):
        model = leg_model.LegModel(leg_model.robot_params(config, 'a', deviations=deviations),
                                   pose=(10.0, 20.0, 0.3), rest=table.stand_still)
        model.walk(list(table.cycle(0)) * 5, PULSE)
        assert model.pose == (10.0, 20.0, 0.3)


def test_the_batched_walk_is_the_per_pulse_kernel(config, table):
    frames_ = list(table.cycle(3)) + list(table.cycle(16)) + list(table.cycle(27))
    durations = np.array([0.025, 0.031, 0.044] * 29)
    one = leg_model.LegModel(leg_model.robot_params(config, 'b'), rest=table.stand_still)
    two = one.copy()
    poses = one.walk(frames_, durations)
    for k, (servos, duration) in enumerate(zip(frames_, durations)):
        two.pulse(servos, duration)
        assert two.pose == tuple(poses[k])
    assert np.array_equal(one.state, two.state)


def test_seeded_runs_repeat_exactly(config, table):
    runs = [steady(leg_model.robot_params(config, 'a'), table, 8) for _ in range(2)]
    assert np.array_equal(runs[0], runs[1])


# --- frames -> motion: the bridge's own frames on the nominal robot (no deviations)

def test_gaits_1_to_15_turn_left_and_17_to_31_right(nominal_turns):
    for gait in range(1, 16):
        assert nominal_turns[gait] > 0.5, f'gait {gait}: {nominal_turns[gait]:+.2f} deg'
    for gait in range(17, 32):
        assert nominal_turns[gait] < -0.5, f'gait {gait}: {nominal_turns[gait]:+.2f} deg'


def test_gait_16_is_nearly_straight_and_walks_forward(nominal, nominal_turns, table):
    assert abs(nominal_turns[16]) < 0.5
    assert abs(nominal_turns[16]) < 0.2 * min(abs(nominal_turns[15]), abs(nominal_turns[17]))
    distance = steady(nominal, table, 16)[:, 0].mean()
    assert 8.0 < distance < 14.0   # a 6.4 cm stroke twice a cycle, less slip


def test_sharper_gaits_turn_more(nominal_turns):
    """Never less (beyond 0.2 deg of noise), strictly more over most levels, and the sharpest
    four levels saturate: once the inner side never lifts it cannot drag any harder."""
    for side in (range(16, 0, -1), range(16, 32)):
        turns = [abs(nominal_turns[g]) for g in side]
        steps = np.diff(turns)
        assert (steps > -0.2).all(), turns
        assert (steps[:11] > 0.5).all(), turns      # levels 1..12 each turn clearly more
        assert turns[-1] > 5 * turns[1]             # the sharpest vs the gentlest


def test_gait_0_stands_still(nominal, table):
    assert np.abs(steady(nominal, table, 0)).max() == 0.0


def test_a_trimmed_robot_deviates_measurably(config, nominal, table):
    # the right side's vertical servos trimmed 2 deg down (legs 0, 2, 4): their feet sit 0.7 mm
    # lower and carry more of the weight
    trims = tuple(-2.0 if (i % 2 == frames.VERTICAL and (i // 2) in frames.RIGHT_LEGS) else 0.0
                  for i in range(12))
    trimmed = leg_model.robot_params(config, 'a', deviations=dataclasses.replace(
        leg_model.NO_DEVIATIONS, trims=trims))
    assert trimmed.legs[0, leg_model.L_V0] == nominal.legs[0, leg_model.L_V0] - 2.0
    assert trimmed.legs[1, leg_model.L_V0] == nominal.legs[1, leg_model.L_V0]
    straight, bent = (steady(p, table, 16, cycles=14)[:, 1] for p in (nominal, trimmed))
    error = math.hypot(straight.std(ddof=1), bent.std(ddof=1)) / math.sqrt(len(straight))
    assert abs(bent.mean() - straight.mean()) > 4 * error   # beyond its own cycle-to-cycle noise


def test_robots_a_and_b_differ_and_their_deviations_are_stated(config, table):
    a, b = leg_model.robot_params(config, 'a'), leg_model.robot_params(config, 'b')
    assert a.deviations != b.deviations
    assert 'seed 1' in a.describe() and 'longer by 3.0 mm' in a.describe()
    ta, tb = steady(a, table, 16)[:, 1].mean(), steady(b, table, 16)[:, 1].mean()
    assert abs(ta - tb) > 1.0


def test_feet_slip_differently_every_cycle(config, nominal, table):
    per_cycle = steady(nominal, table, 16, cycles=10)
    assert per_cycle[:, 0].std() > 0.01          # noise on: cycles differ
    quiet = dataclasses.replace(config, slip_sd=0.0)
    exact = steady(leg_model.robot_params(quiet, 'a', deviations=False), table, 16, cycles=10)
    assert exact[:, 0].std() < 1e-9               # no noise: every steady cycle alike
    assert genes.PULSES_PER_CYCLE == 29
