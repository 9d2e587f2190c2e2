"""`team_goal TEAM_FILE`: one RunTeam goal from a team file, without rclpy: the command line,
its checks, and the lines printed for each feedback and for the result.

    ros2 run servobot_bridge team_goal best_team.yaml
    ./run servobot_bridge team_goal best_team.yaml
"""
import argparse
import math

from servobot_sim import ros_names, team_io
from servobot_sim.units import to_units

EXIT_OK, EXIT_FAILED, EXIT_USAGE = 0, 1, 2
STEPS_MAX = 100000


class _Parser(argparse.ArgumentParser):
    """A usage error is one line on stderr (exit 2)."""

    def error(self, message):
        self.exit(EXIT_USAGE, f'{self.prog}: error: {message} (see --help)\n')


def build_parser():
    p = _Parser(prog='team_goal', description='Send one RunTeam goal (a team trial) built from '
                'a team file, print a line per gait cycle and the result; exit 0 if the trial '
                'ran to its end, 1 if it was refused, stopped or failed. Ctrl-C cancels it.')
    p.add_argument('team', help="team file (an evolve run's best_team.yaml or elite_team.yaml)")
    actions = ros_names.RUN_TEAM_ACTIONS
    p.add_argument('--action', default=actions['robots'],
                   help=f"the RunTeam action (default {actions['robots']}: deploy; "
                        f"{actions['lab']} or {actions['sim']} for the lab's or the sim's)")
    p.add_argument('--max-steps', type=int, default=0,
                   help=f"gait cycles, 1..{STEPS_MAX}; 0 (default): the paper's 200")
    p.add_argument('--where-they-stand', action='store_true',
                   help='start from where the robots and the box stand (from_start_poses '
                        "false) instead of the paper's start poses")
    p.add_argument('--timeout', type=float, default=10.0,
                   help='seconds to wait for the action server (default 10)')
    return p


def check(args):
    """The team (team_io.TeamSpec) of valid arguments; ValueError names the argument."""
    if not 0 <= args.max_steps <= STEPS_MAX:
        raise ValueError(f'--max-steps = {args.max_steps} is out of range 0..{STEPS_MAX}')
    if not (math.isfinite(args.timeout) and 0 < args.timeout <= 600):
        raise ValueError(f'--timeout = {args.timeout} must be a number of seconds in (0, 600]')
    team = team_io.load_team_yaml(args.team)
    if team.stage != team_io.STAGE_TEAM:
        raise ValueError(f'{args.team}: stage = {team.stage}: a team trial runs both robots '
                         '(stage 2)')
    return team


def feedback_line(feedback):
    box = feedback.box.pose.position
    contact = ''.join(name for name, c in (('A', feedback.contact_a), ('B', feedback.contact_b))
                      if c)
    return (f'gait cycle {feedback.step}: box at ({to_units(box.x):.1f}, {to_units(box.y):.1f})'
            + (f', {contact} touched it' if contact else ''))


def result_lines(result):
    """The result, as the lines printed, and the exit status."""
    def number(v, fmt='{:.1f}'):
        return 'n/a' if not math.isfinite(v) else fmt.format(v)
    lines = [f'end_reason: {result.end_reason}', f'success: {str(result.success).lower()}',
             f'message: {result.message}', f'steps: {result.steps}',
             f'fitness: {number(result.fitness)}',
             f'predicted_fitness: {number(result.predicted_fitness)}',
             f'reality_gap: {number(result.reality_gap, "{:.3f}")}',
             f'worst_offset_pulses: {result.worst_offset_pulses}']
    return lines, EXIT_OK if result.success else EXIT_FAILED
