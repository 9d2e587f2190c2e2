"""The frame encoder: the paper's bit layout, the 29-pulse tripod cycle, turns, the YAML table."""
import copy
import hashlib
import pathlib

import pytest
import yaml

from servobot_bridge import frames
from servobot_bridge.frames import HORIZONTAL, VERTICAL
from servobot_sim import genes

CONFIG = pathlib.Path(__file__).resolve().parent.parent / 'config' / frames.GAIT_FILE


@pytest.fixture(scope='module')
def table():
    return frames.load_gait_table(CONFIG)


@pytest.fixture()
def doc():
    return yaml.safe_load(CONFIG.read_text())


def test_paper_examples():
    # "The number 001000000000 would lift the front left leg up"
    assert frames.frame_from_bits('001000000000') == 0b001000000000
    assert frames.servo_mask(1, VERTICAL) == 0b001000000000
    assert frames.servo_of_bit(9) == (1, VERTICAL)
    assert 1 in frames.LEFT_LEGS
    # "...and 000001000000 would pull the second right leg backward"
    assert frames.servo_mask(2, HORIZONTAL) == 0b000001000000
    assert frames.servo_of_bit(6) == (2, HORIZONTAL)
    assert frames.RIGHT_LEGS.index(2) == 1   # the second leg from the front on the right


def test_all_twelve_servos():
    seen = set()
    for leg in range(6):
        for servo in (VERTICAL, HORIZONTAL):
            mask = frames.servo_mask(leg, servo)
            text = frames.bits_of(mask)
            assert text.count('1') == 1 and text.index('1') == 2 * leg + servo
            assert frames.servo_of_bit(frames.servo_bit(leg, servo)) == (leg, servo)
            side = frames.RIGHT_MASK if leg % 2 == 0 else frames.LEFT_MASK
            assert mask & side
            kind = frames.VERTICAL_MASK if servo == VERTICAL else frames.HORIZONTAL_MASK
            assert mask & kind
            seen.add(mask)
    assert len(seen) == 12 and sum(seen) == frames.SERVO_MASK
    assert frames.RIGHT_LEGS == (0, 2, 4) and frames.LEFT_LEGS == (1, 3, 5)
    assert frames.RIGHT_MASK & frames.LEFT_MASK == 0
    assert frames.RIGHT_MASK | frames.LEFT_MASK == frames.SERVO_MASK
    assert frames.VERTICAL_MASK == 0b101010101010
    with pytest.raises(ValueError, match='leg'):
        frames.servo_bit(6, VERTICAL)
    with pytest.raises(ValueError, match='servo'):
        frames.servo_bit(0, 2)


def test_straight_cycle_is_29_frames_of_a_tripod_gait(table):
    cycle = table.cycle(genes.TURN_STRAIGHT)
    assert len(cycle) == genes.PULSES_PER_CYCLE == 29
    assert cycle == table.base_cycle
    assert sum(hold for _, hold in table.activations) == 29
    tripod_a = frames.legs_mask((0, 3, 4), (VERTICAL,))
    tripod_b = frames.legs_mask((1, 2, 5), (VERTICAL,))
    lifted_a = lifted_b = 0
    for servos in cycle:
        lifted = servos & frames.VERTICAL_MASK
        assert lifted in (0, tripod_a, tripod_b), 'three legs always stand'
        lifted_a += lifted == tripod_a
        lifted_b += lifted == tripod_b
    assert lifted_a > 0 and lifted_b > 0
    assert cycle[-1] == table.stand_still   # ends in the rest pose it starts from


@pytest.mark.parametrize('turn', range(1, 32))
def test_each_turn_reduces_its_inner_side(table, turn):
    right, left = genes.side_pulses(turn)
    schedule = table.schedule(turn)
    assert sum(r for r, _ in schedule) == right
    assert sum(the_left for _, the_left in schedule) == left
    if turn > genes.TURN_STRAIGHT:
        inner, outer, inner_pulses = frames.RIGHT_MASK, frames.LEFT_MASK, right  # legs 0, 2, 4
    elif turn < genes.TURN_STRAIGHT:
        inner, outer, inner_pulses = frames.LEFT_MASK, frames.RIGHT_MASK, left   # legs 1, 3, 5
    else:
        assert table.cycle(turn) == table.base_cycle
        return
    assert inner_pulses == 29 - abs(turn - genes.TURN_STRAIGHT)
    cycle = table.cycle(turn)
    assert len(cycle) == 29
    previous = table.base_cycle[-1]
    for p, (servos, base) in enumerate(zip(cycle, table.base_cycle)):
        assert servos & outer == base & outer, 'the outer side runs the base cycle'
        steps = schedule[p][0] if inner == frames.RIGHT_MASK else schedule[p][1]
        if steps:
            assert servos & inner == base & inner
        else:  # a dropped pulse: the inner side holds its last activation, feet down
            assert servos & inner == previous & inner
            assert servos & inner & frames.VERTICAL_MASK == 0
        previous = servos
    assert cycle != table.base_cycle


def test_sharper_turns_drag_more(table):
    def inner_lifted(turn):
        inner = frames.RIGHT_MASK if turn > 16 else frames.LEFT_MASK
        return sum(bin(s & inner & frames.VERTICAL_MASK).count('1') for s in table.cycle(turn))
    for sharper, gentler in ((31, 17), (1, 15)):
        levels = range(gentler, sharper + 1) if sharper > gentler \
            else range(gentler, sharper - 1, -1)
        counts = [inner_lifted(t) for t in levels]
        assert counts == sorted(counts, reverse=True)
        assert counts[0] > counts[-1]
    assert len({table.cycle(t) for t in range(32)}) == 32, 'every gait index is distinct'


def test_stand_still(table):
    assert table.cycle(genes.TURN_STAND_STILL) == (table.stand_still,) * 29
    assert table.stand_still & frames.VERTICAL_MASK == 0
    assert table.schedule(0) == ((False, False),) * 29
    for bad in (128, -1, 2.5):
        with pytest.raises(ValueError, match=r'0\.\.127'):
            table.cycle(bad)
    with pytest.raises(ValueError, match='stand still is gait 0 at every speed'):
        table.cycle(32)


# every gait's 29 frames at speed 0 as frames.py built them before speed levels existed
SPEED_ZERO_FRAMES_SHA256 = 'ab6b21a2ff964bc64b77be75045ed859eb17b9ab22bf0310f24d9ecee128f584'


def test_speed_zero_keeps_every_gaits_frames(table):
    frames_ = [table.cycle(genes.gait_code(t, 0)) for t in range(genes.TURN_MAX + 1)]
    assert hashlib.sha256(repr(frames_).encode()).hexdigest() == SPEED_ZERO_FRAMES_SHA256


def test_frames_at_every_speed_keep_the_cycles_structure(table):
    """Legs return to where they began, the tripods alternate (never both lifted, three feet
    always down), and every leg gets SPEED_PULSES fewer pulses of motion per level."""
    tripod_a = frames.legs_mask((0, 3, 4), (VERTICAL,))
    tripod_b = frames.legs_mask((1, 2, 5), (VERTICAL,))
    for turn in range(1, genes.TURN_MAX + 1):
        for speed in range(genes.SPEED_LEVELS):
            gait = genes.gait_code(turn, speed)
            cycle = table.cycle(gait)
            assert len(cycle) == frames.PULSES_PER_CYCLE
            assert cycle[-1] == table.base_cycle[-1], (turn, speed)   # back where it began
            assert not any(f & tripod_a and f & tripod_b for f in cycle), (turn, speed)
            b_first = [p for p, f in enumerate(cycle) if f & tripod_b]
            a_first = [p for p, f in enumerate(cycle) if f & tripod_a]
            if b_first and a_first:
                assert max(b_first) < min(a_first)   # B steps, then A
            right, left = frames.side_dropped(gait)
            base_right, base_left = genes.side_pulses(turn)
            assert (right, left) == (29 - base_right + 2 * speed, 29 - base_left + 2 * speed)
            moving = [sum(1 for go in table.schedule(gait) if go[k]) for k in (0, 1)]
            assert moving == [29 - right, 29 - left]


def test_lift_pulses_of_every_gait_and_speed(table):
    """The rule doc/hardware.md states: a side keeps max(0, 12 - its dropped pulses) lift
    pulses, so the outer side of any turn keeps at least 12 - 2 * SPEED_MAX = 6."""
    for turn in range(1, genes.TURN_MAX + 1):
        for speed in range(genes.SPEED_LEVELS):
            gait = genes.gait_code(turn, speed)
            lifts = table.lift_pulses(gait)
            assert lifts == tuple(max(0, 12 - d) for d in frames.side_dropped(gait))
            assert max(lifts) >= 12 - genes.SPEED_PULSES * genes.SPEED_MAX
    assert table.lift_pulses(16) == (12, 12)
    assert table.lift_pulses(genes.gait_code(16, 3)) == (6, 6)
    assert table.lift_pulses(genes.gait_code(1, 0)) == (12, 0)


def test_dropped_pulses_open_each_step(table):
    # the shipped gait's two steps: tripod B lifts at pulse 0, tripod A at pulse 14
    assert table.steps == ((0, 14), (14, 15))
    assert frames.lift_starts(table.base_cycle) == (0, 14)
    for dropped in range(0, 30):
        pulses = frames.dropped_pulses(dropped, table.steps)
        assert len(set(pulses)) == dropped and list(pulses) == sorted(pulses)
        first = [p for p in pulses if p < 14]
        second = [p for p in pulses if p >= 14]
        assert first == list(range(len(first))) and second == list(range(14, 14 + len(second)))
        assert abs(len(first) - dropped * 14 / 29) <= 0.5 + 1e-9   # shared by step length
    assert frames.dropped_pulses(1, table.steps) == (14,)
    assert frames.dropped_pulses(15, table.steps) == tuple(range(0, 7)) + tuple(range(14, 22))
    # a step that wraps round the cycle's end
    assert frames.dropped_pulses(3, ((20, 14), (5, 15))) == (5, 6, 20)
    with pytest.raises(ValueError, match='0..29'):
        frames.dropped_pulses(30, table.steps)
    for turn in range(1, 32):   # at a step's start the inner side stands on all its feet
        for p, steps in enumerate(table.schedule(turn)):
            if not all(steps):
                assert table.cycle(turn)[p - 1] & frames.VERTICAL_MASK & \
                    (frames.RIGHT_MASK if not steps[0] else frames.LEFT_MASK) == 0


def test_bits_round_trip():
    for servos in range(0, 4096, 37):
        assert frames.frame_from_bits(frames.bits_of(servos)) == servos
    for bad in ('00100000000', '00100000000x', 1000, None):
        with pytest.raises(ValueError, match='12-character string'):
            frames.frame_from_bits(bad)


@pytest.mark.parametrize('edit, message', [
    (lambda d: d.update(speed=2), "unknown key 'speed'.*allowed: stand_still, activations"),
    (lambda d: d.pop('stand_still'), "missing key 'stand_still'"),
    (lambda d: d['activations'][1].update(pulses=3), r"activations\[1\]: unknown key 'pulses'"),
    (lambda d: d['activations'][0].update(bits=1111000011),
     r'activations\[0\].bits must be a quoted 12-character string'),
    (lambda d: d['activations'][0].update(bits='0011110000'),
     r'activations\[0\].bits must be a quoted 12-character string'),
    (lambda d: d['activations'][2].update(hold=0), r'activations\[2\].hold must be .* 1..29'),
    (lambda d: d['activations'][2].update(hold='2'), r'activations\[2\].hold must be .* 1..29'),
    (lambda d: d['activations'][1].update(hold=7), 'hold counts sum to 28, must sum to 29'),
    (lambda d: d.update(stand_still='100101000001'), 'stand_still .* vertical servo bit'),
    (lambda d: d.update(activations=[]), 'activations must be a non-empty list'),
])
def test_yaml_is_validated(doc, edit, message):
    bad = copy.deepcopy(doc)
    edit(bad)
    with pytest.raises(ValueError, match=message):
        frames.gait_table_from_dict(bad, frames.GAIT_FILE)


def test_yaml_file_errors_name_the_file(tmp_path):
    path = tmp_path / 'bad.yaml'
    path.write_text('stand_still: [\n')
    with pytest.raises(ValueError, match='bad.yaml: not valid YAML'):
        frames.load_gait_table(path)
    path.write_text("stand_still: '000101000001'\nactivations:\n  - {bits: '0', hold: 29}\n")
    with pytest.raises(ValueError, match=r'bad.yaml: activations\[0\].bits'):
        frames.load_gait_table(path)


def test_installed_table_is_the_source_table():
    assert frames.load_gait_table().base_cycle == frames.load_gait_table(CONFIG).base_cycle
