"""Chromosomes for tests, from (turn, repetitions) lists: as arrays and as messages, one way.

A cycle is given as a list of (turn, repetitions) genes and padded to GENES_PER_CYCLE (9) with
(0, 0): genes of 0 repetitions, which the CGA controller skips. The defaults are the same in
every helper here, and each one is spelled out so a test never leans on a hidden one:

- push=(): no push genes. The push cycle is nine skipped genes, so a robot stands still once
  it has touched the box; a test that needs the push cycle to walk passes it;
- robot=ROBOT_A (Chromosome.ROBOT_A), ident=0 (Chromosome.id), fitness=nan (not evaluated);
- a team: stage=STAGE_TEAM (Team.STAGE_TEAM), fitness=nan, partner_scheme='' (none named).

The arrays need no ROS (core tests use them without it, in make test-distro); the message
helpers import servobot_msgs when called.

WALK is the gene list of one long straight walk: gait 16 for 31 repetitions.
"""
import math

from servobot_sim import genes

STRAIGHT = genes.TURN_STRAIGHT
WALK = ((STRAIGHT, genes.REPETITIONS_MAX),)   # straight ahead, 31 gait cycles
ROBOT_A, ROBOT_B = 0, 1   # Chromosome.ROBOT_A, ROBOT_B (a test holds them equal)
STAGE_TEAM = 2            # Team.STAGE_TEAM


def cycle(pairs):
    """`pairs` as GENES_PER_CYCLE (turn, repetitions) tuples, padded with (0, 0)."""
    pairs = [tuple(p) for p in pairs]
    if len(pairs) > genes.GENES_PER_CYCLE:
        raise ValueError(f'a cycle holds at most {genes.GENES_PER_CYCLE} genes, got '
                         f'{len(pairs)}')
    return pairs + [(0, 0)] * (genes.GENES_PER_CYCLE - len(pairs))


def chromosome(approach, push=()):
    """A (2, 9, 2) uint8 chromosome array (servobot_sim.genes), values checked there."""
    return genes.genes_from_cycles(cycle(approach), cycle(push))


def chromosome_msg(approach, push=(), robot=ROBOT_A, ident=0, fitness=math.nan):
    """A servobot_msgs/Chromosome; its values are not checked (a test may send bad ones)."""
    from servobot_msgs.msg import Chromosome, Gene  # ROS messages: only where they are used
    return Chromosome(robot=robot, id=ident, fitness=fitness,
                      approach_cycle=[Gene(turn=t, repetitions=r) for t, r in cycle(approach)],
                      push_cycle=[Gene(turn=t, repetitions=r) for t, r in cycle(push)])


def team_msg(robot_a, robot_b, stage=STAGE_TEAM, fitness=math.nan, partner_scheme=''):
    """A servobot_msgs/Team of two Chromosome messages."""
    from servobot_msgs.msg import Team  # ROS messages: only where they are used
    return Team(robot_a=robot_a, robot_b=robot_b, stage=stage, fitness=fitness,
                partner_scheme=partner_scheme)


def regain_chromosome(approach, push=(), regain=(), layout='regain'):
    """A (3, 9, 2) uint8 chromosome of the regain layout (its third cycle: `regain`)."""
    return genes.genes_from_cycles(cycle(approach), cycle(push), layout=layout,
                                   regain_cycle=cycle(regain))
