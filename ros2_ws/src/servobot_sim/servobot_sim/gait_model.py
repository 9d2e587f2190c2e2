"""The `ideal` gait table, derived from a pulse-count model of the ServoBot's tripod gait.

doc/model.md, "The gait tables", gives the model this module implements (each side's stroke
from its share of the cycle's 29 pulses, the differential-drive arc and its chord) and the
reasons for its parameters STRIDE, DRAG and TRACK. `python -m servobot_sim.gait_model -o
config/gait_table_ideal.yaml` regenerates the shipped table; a test holds the file equal to
this output, HEADER included (the file's comment, which restates the model for its reader).
"""
import argparse
import math
import sys

from . import genes

STRIDE = 5.0   # units (~cm) per straight gait cycle: a small hexapod's tripod stride
DRAG = 0.5     # a planted side loses half a pulse's stroke per pulse it misses
TRACK = 6.0    # units between the two sides' feet: the robot's 6-unit diameter
DECIMALS = 4

HEADER = """\
# ServoBot gait table: what one gait cycle (29 pulses of ~25 ms) of each gait does.
# gait: index as Gene.turn (1..15 left sharpest->gentlest, 16 straight, 17..31 right
#       gentlest->sharpest; 0 = stand still is implicit and not listed)
# distance: units (~1 cm) the robot's centre moves per gait cycle (straight-line displacement)
# turn: degrees the heading changes per gait cycle, + = left (counter-clockwise)
#
# The paper measured these on its ServoBot but did not print them. This default comes from a
# pulse-count model (servobot_sim/gait_model.py), not from measurement:
#   The inner side of a turn gets p = 29 - |gait - 16| of the cycle's 29 pulses (28..14).
#   stroke(p) = stride * (p - drag * (29 - p)) / 29   per side: a shorter stroke, and planted
#                                                    feet dragging for the missing pulses
#   theta = (stroke(right) - stroke(left)) / track    heading change, radians
#   arc   = (stroke(right) + stroke(left)) / 2        path length of the centre
#   distance = 2 * arc / theta * sin(theta / 2)       the arc's chord (arc when straight)
#   turn = degrees(theta)
# with stride = {stride} units (a tripod stride of a few cm), drag = {drag},
# track = {track} units (the robot's diameter). Values rounded to {decimals} decimals.
# Regenerate: python -m servobot_sim.gait_model --stride {stride} --drag {drag} --track {track}
# To use your own robot's measurements, write a file of this form (all 31 gaits; optionally
# distance_sd, turn_sd and cycles per gait and a calibration mapping, as the lab's calibration
# writes them) and pass its path as the gait table.
"""


def derive_gait_rows(stride=STRIDE, drag=DRAG, track=TRACK, decimals=DECIMALS):
    """The 31 gaits as dicts {gait, distance, turn} (gait 1..31) from the pulse-count model."""
    for name, value, low in (('stride', stride, 0.0), ('track', track, 0.0)):
        if not _finite(value) or value <= low:
            raise ValueError(f'{name} must be a finite number > 0, got {value!r}')
    # The shortest inner side (14 pulses) must still stroke forward, or the model means nothing.
    lowest = genes.PULSES_PER_CYCLE - genes.TURN_LEVELS
    drag_max = lowest / (genes.PULSES_PER_CYCLE - lowest)
    if not _finite(drag) or not 0.0 <= drag <= drag_max:
        raise ValueError(f'drag must be a number in 0..{drag_max:.4f} (the inner side must '
                         f'still stroke forward), got {drag!r}')
    pulses = genes.PULSES_PER_CYCLE
    rows = []
    for gait in range(1, genes.TURN_MAX + 1):
        right, left = genes.side_pulses(gait)
        s_right = stride * (right - drag * (pulses - right)) / pulses
        s_left = stride * (left - drag * (pulses - left)) / pulses
        theta = (s_right - s_left) / track
        arc = (s_right + s_left) / 2.0
        distance = arc if theta == 0.0 else 2.0 * arc / theta * math.sin(theta / 2.0)
        rows.append({'gait': gait, 'distance': round(distance, decimals),
                     'turn': round(math.degrees(theta), decimals) + 0.0})
    return rows


def gait_table_yaml(stride=STRIDE, drag=DRAG, track=TRACK, decimals=DECIMALS):
    """The gait table file's text for these model parameters (the shipped file uses defaults)."""
    rows = derive_gait_rows(stride, drag, track, decimals)
    lines = [HEADER.format(stride=stride, drag=drag, track=track, decimals=decimals)]
    lines.append(f"description: 'pulse-count model: stride {stride}, drag {drag}, "
                 f"track {track}'\n")
    lines.append('gaits:\n')
    for row in rows:
        right, left = genes.side_pulses(row['gait'])
        level = row['gait'] - genes.TURN_STRAIGHT
        kind = 'straight' if level == 0 else ('left' if level < 0 else 'right')
        lines.append(f"  - {{gait: {row['gait']}, distance: {row['distance']:.{decimals}f}, "
                     f"turn: {row['turn']:.{decimals}f}}}"
                     f'  # {kind}, pulses right {right} left {left}\n')
    return ''.join(lines)


def _finite(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog='gait_table', description='Write the pulse-count-model gait table as YAML.')
    parser.add_argument('--stride', type=float, default=STRIDE,
                        help=f'units per straight gait cycle (default {STRIDE})')
    parser.add_argument('--drag', type=float, default=DRAG,
                        help=f'stroke lost per missing pulse, in pulses (default {DRAG})')
    parser.add_argument('--track', type=float, default=TRACK,
                        help=f"units between the two sides' feet (default {TRACK})")
    parser.add_argument('-o', '--output', help='file to write (default: standard output)')
    args = parser.parse_args(argv)
    try:
        text = gait_table_yaml(args.stride, args.drag, args.track)
        if args.output:
            with open(args.output, 'w', encoding='utf-8') as stream:
                stream.write(text)
        else:
            sys.stdout.write(text)
    except (ValueError, OSError) as exc:
        print(f'gait_table: {exc}', file=sys.stderr)
        return 2
    return 0


if __name__ == '__main__':
    sys.exit(main())
