"""The golden lab: the scenarios test_lab_golden.py replays, and the writer of lab_golden.json.

The virtual lab stands in for the two real robots, so its world must not change by accident: the
poses after fixed gait sequences, the box's pushes (one robot alone, both jointly), the bumper,
two robots that meet, the serial path's paired Stamp pulses, team trials (lab.run_team and
LabRobots), the tracker, the arena and the pulse period, for the shipped robots (deviation seeds
1 and 2), robots of seeds 3/4, 7/8 and 22/23, other slip-noise seeds and the nominal robot.
Every value is exact: the lab is deterministic (seeded), and JSON keeps a float's repr, which
round-trips.

lab_golden.json was written by the code before the lab had a package of its own (commit
93b9d2b, the lab in servobot_bridge, LabRobots in pal_evolver.anytime):

    cd /work/base && tools/with_env.sh python \\
        /work/main/ros2_ws/src/servobot_lab/test/data/make_lab_golden.py --code base

`--code current` records today's servobot_lab instead: rewrite the file only as a decision to
change the world, never to make the test pass. Scenarios take the code through `code`, a
namespace of Lab, LabConfig, run_gaits, run_team, fast_pulse_s, Tracker, LabRobots and
load_gait_table, so the same scenario runs on either.
"""
import argparse
import json
import math
import pathlib
import types

import numpy as np

from servobot_sim import genes

GOLDEN = pathlib.Path(__file__).with_name('lab_golden.json')
TURN_LEFT_SHARPEST, STRAIGHT, TURN_RIGHT_SHARPEST, STAND_STILL = 1, 16, 31, 0
# the labs: deviation seeds (None: config/servobot_robot.yaml's, 1 and 2), foot-slip seeds
# (None: the deviation seeds) and whether the robots deviate from the nominal one at all
LABS = {
    'shipped': {},
    'seeds_3_4': {'seeds': {'a': 3, 'b': 4}},
    'seeds_7_8': {'seeds': {'a': 7, 'b': 8}},
    'seeds_22_23': {'seeds': {'a': 22, 'b': 23}},
    'slip_99_100': {'noise_seeds': {'a': 99, 'b': 100}},
    'nominal': {'deviations': False},
}
# robots 4 units below and left of the box, facing it: they push two faces at once
PERPENDICULAR = dict(robot_a=(128.0, 112.0, math.pi / 2), robot_b=(112.0, 128.0, 0.0),
                     box=(125.0, 125.0))
NEAR_BOX = dict(robot_a=(128.0, 104.0, math.pi / 2), robot_b=(104.0, 128.0, 0.0),
                box=(125.0, 125.0))


def chromosome(approach, push=((STRAIGHT, 31),)):
    pad = [(0, 0)] * genes.GENES_PER_CYCLE
    return genes.genes_from_cycles((list(approach) + pad)[:9], (list(push) + pad)[:9])


# a team from the start poses: a turns left toward the box, b right; a ends pushing alone
FROM_START = (chromosome([(1, 3), (15, 31)], [(15, 31)]),
              chromosome([(23, 5), (17, 31)], [(17, 31)]))
AT_THE_BOX = (chromosome([(18, 31)]), chromosome([(16, 31)]))   # from NEAR_BOX: joint pushes
RANDOM_TEAM = tuple(np.random.default_rng(2024).integers(0, 32, size=(2,) + genes.GENOME_SHAPE))


def plain(value):
    """JSON's types of a value: lists for tuples and arrays, Python numbers."""
    if isinstance(value, dict):
        return {str(k): plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [plain(v) for v in value]
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return float(value)
    return value


def snapshot(lab):
    snap = lab.snapshot()
    return {'box': snap['box'], 'ended': snap['ended'], 'joint_pushes': snap['joint_pushes'],
            'holds': snap['holds'], 'robots': snap['robots']}


def gait_run(run):
    return {'robot': run.robot, 'gaits': run.gaits, 'path': run.path, 'box': run.box,
            'contact': run.contact, 'robot_contact': run.robot_contact,
            'end_reason': run.end_reason, 'pulse_s': run.pulse_s}


def team_trial(trial):
    return {'fitness': trial.fitness, 'stage': trial.stage, 'steps': trial.steps,
            'end_reason': trial.end_reason, 'paths': trial.paths, 'gaits': trial.gaits,
            'contact': trial.contact, 'endurance': trial.endurance, 'cycle': trial.cycle,
            'joint_pushes': trial.joint_pushes, 'pulse_s': trial.pulse_s}


def cycle_state(lab, names=('a', 'b')):
    poses = lab.poses()
    return {'box': poses['box'][:2], 'joint_pushes': lab.joint_pushes, 'ended': lab.ended,
            **{name: {'pose': poses[name], 'endurance': lab.robot(name).endurance,
                      'cycles': lab.robot(name).cycles, 'pushes': lab.robot(name).pushes,
                      'bumper': lab.bumper(name), 'contact': lab.robot(name).contact}
               for name in names}}


# --------------------------------------------------------------------------------------------
# The scenarios of one lab: each builds its own lab, so none depends on another

def gaits(code, spec):
    """Gait sequences from rest: straight, the sharpest turns both ways, stand still, gentle
    turns, then a change of gait on the moving robot (its legs not rested)."""
    lab = code.Lab(**spec)
    lab.place(robot_a=(60.0, 60.0, 0.0), robot_b=(190.0, 60.0, math.pi / 2), rest_legs=True)
    first = code.run_gaits(lab, 'a', [(STRAIGHT, 3), (TURN_LEFT_SHARPEST, 2),
                                      (TURN_RIGHT_SHARPEST, 2), (STAND_STILL, 2), (8, 2),
                                      (24, 2), (STRAIGHT, 1)], rest_legs=True)
    changed = code.run_gaits(lab, 'a', [(12, 2), (STRAIGHT, 2), (20, 1)])
    other = code.run_gaits(lab, 'b', [(TURN_RIGHT_SHARPEST, 3), (STRAIGHT, 2),
                                      (TURN_LEFT_SHARPEST, 3), (STAND_STILL, 1), (20, 2)],
                           rest_legs=True)
    return {'a': gait_run(first), 'a_changed': gait_run(changed), 'b': gait_run(other),
            'lab': snapshot(lab)}


def pulses(code, spec):
    """Pulse by pulse (Lab.pulse, one robot, the other standing): a straight cycle whose odd
    pulses are held as a missed window holds them, then a stand-still cycle."""
    lab = code.Lab(**spec)
    table = lab.gait_table
    lab.place(robot_a=(60.0, 60.0, 0.3), rest_legs=True)
    trace = []
    sequence = [(s, 0.045 if k % 2 else 0.025) for k, s in enumerate(table.cycle(STRAIGHT))]
    sequence += [(s, 0.025) for s in table.cycle(STAND_STILL)]
    for servos, duration in sequence:
        outcome = lab.pulse('a', servos, duration, t=len(trace) * 0.025)
        trace.append({'pose': lab.poses()['a'], 'cycle_done': outcome.cycle_done})
    return {'trace': trace, 'lab': snapshot(lab)}


def lone_push(code, spec):
    """Robot b pushes the box alone along +x: its force halves every gait cycle (E grows)."""
    lab = code.Lab(**spec)
    lab.place(robot_a=(40.0, 20.0, 0.0), robot_b=(104.0, 125.0, 0.0), box=(125.0, 125.0),
              rest_legs=True)
    pulse_s = code.fast_pulse_s()
    cycles = []
    for _ in range(8):
        for servos in lab.gait_table.cycle(STRAIGHT):
            lab.pulse_both({'b': servos}, pulse_s)
        cycles.append(cycle_state(lab))
    return {'cycles': cycles, 'lab': snapshot(lab)}


def joint_push(code, spec):
    """Robot a pushes alone for four gait cycles (its E grows), then both push two faces at
    once: the joint push sets both endurance counts to 0."""
    lab = code.Lab(**spec)
    lab.place(**PERPENDICULAR, rest_legs=True)
    pulse_s = code.fast_pulse_s()
    table = lab.gait_table
    cycles = []
    for k in range(9):
        gait_b = STAND_STILL if k < 4 else STRAIGHT
        for servos_a, servos_b in zip(table.cycle(STRAIGHT), table.cycle(gait_b)):
            lab.pulse_both({'a': servos_a, 'b': servos_b}, pulse_s)
        cycles.append(cycle_state(lab))
    return {'cycles': cycles, 'lab': snapshot(lab)}


def bumper(code, spec):
    """The switch: closed within bumper_reach of a face (no pulse), and as a robot walks in."""
    lab = code.Lab(**spec)
    near = {}
    for x in (115.4, 115.49, 115.5, 115.51, 115.6):   # the box's -x face is at 116, reach 0.5
        lab.place(robot_a=(x, 125.0, 0.0), rest_legs=True)
        near[f'a {x!r}'] = [lab.bumper('a'), lab.bumper('b')]
    lab.place(robot_a=(60.0, 60.0, 0.0))
    for y in (134.49, 134.5, 134.51):   # its +y face is at 134
        lab.place(robot_b=(125.0, y, -math.pi / 2), rest_legs=True)
        near[f'b {y!r}'] = [lab.bumper('a'), lab.bumper('b')]
    lab.place(robot_a=(100.0, 125.0, 0.0), rest_legs=True)
    pulse_s = code.fast_pulse_s()
    walk = []
    for _ in range(3):
        for servos in lab.gait_table.cycle(STRAIGHT):
            outcome = lab.pulse_both({'a': servos}, pulse_s)['a']
            walk.append([lab.poses()['a'][0], outcome.bumper, outcome.contact, outcome.pushed])
    return {'near': near, 'walk': walk, 'lab': snapshot(lab)}


def robots_meet(code, spec):
    """Two robots walking at each other: the robot-robot rule refuses the steps that would bring
    them closer than a diameter (blocked), whatever the box does."""
    lab = code.Lab(**spec)
    lab.place(robot_a=(60.0, 60.0, 0.0), robot_b=(75.0, 61.0, math.pi), rest_legs=True)
    pulse_s = code.fast_pulse_s()
    blocked = []
    for _ in range(3):
        for servos_a, servos_b in zip(lab.gait_table.cycle(STRAIGHT), lab.gait_table.cycle(20)):
            out = lab.pulse_both({'a': servos_a, 'b': servos_b}, pulse_s)
            blocked.append([out['a'].blocked, out['b'].blocked])
    return {'blocked': blocked, 'state': cycle_state(lab), 'lab': snapshot(lab)}


def stamp_pulses(code, spec):
    """The serial path: two Stamps pulsing 4 ms apart (Lab.stamp_pulse pairs their holds), b on
    its bridge's schedule, pushing two faces of the box."""
    lab = code.Lab(**spec)
    lab.place(**PERPENDICULAR, rest_legs=True)
    period = 0.025
    lab.pulse_period = period
    sequence = list(lab.gait_table.cycle(STRAIGHT)) * 3 + [lab.gait_table.stand_still] * 3
    lab.set_schedule('b', 1000.0 + 0.004, period)
    resolved = []
    for k, servos in enumerate(sequence):
        t = 1000.0 + k * period
        for name, at in (('a', t), ('b', t + 0.004)):
            out = lab.stamp_pulse(name, servos, at, frame=True, hold_max=0.1, frame_t=at - 0.001)
            resolved.append(sorted((n, o.pushed, o.contact, o.bumper, o.cycle_done)
                                   for n, o in out.items()))
    return {'resolved': resolved, 'state': cycle_state(lab), 'lab': snapshot(lab)}


def team_from_start(code, spec):
    """lab.run_team from the paper's start poses, the paper's 200 gait cycles."""
    return team_trial(code.run_team(code.Lab(**spec), *FROM_START))


def team_at_the_box(code, spec):
    """lab.run_team from where the robots stand (NEAR_BOX): joint pushes."""
    lab = code.Lab(**spec)
    lab.place(**NEAR_BOX, rest_legs=True)
    trial = code.run_team(lab, *AT_THE_BOX, max_steps=30, from_start_poses=False)
    return {'trial': team_trial(trial), 'lab': snapshot(lab)}


def stage_1(code, spec):
    """Stage-1 trials: each robot alone, the partner out of the arena (the lab adopts the box)."""
    out = {}
    for name, given in (('a', {'genes_a': FROM_START[0]}), ('b', {'genes_b': FROM_START[1]})):
        lab = code.Lab(**spec)
        trial = code.run_team(lab, **given, max_steps=40, bumper_debounce=3)
        out[name] = {'trial': team_trial(trial), 'poses': lab.poses()}
    return out


def random_team(code, spec):
    """A seeded random team (any genes, repetitions 0 too), 60 gait cycles."""
    return team_trial(code.run_team(code.Lab(**spec), *RANDOM_TEAM, max_steps=60))


SCENARIOS_OF_A_LAB = (gaits, pulses, lone_push, joint_push, bumper, robots_meet, stamp_pulses,
                      team_from_start, team_at_the_box, stage_1, random_team)


# --------------------------------------------------------------------------------------------
# Scenarios of the lab as a whole

def config(code, spec=None):
    """The lab's world (LabConfig()) and its pulse period at each line setting."""
    cfg = code.LabConfig()
    arena = {name: getattr(cfg.arena, name) for name in (
        'arena_size', 'box_size', 'box_start', 'robot_diameter', 'start_a', 'start_b',
        'max_steps', 'oblique_threshold', 'contact_turn', 'face_friction', 'pusher_pace',
        'box_load', 'execution_noise')}
    return {'arena': arena, 'contact_rules': cfg.arena.contact_rules,
            'bumper_reach': cfg.bumper_reach,
            'fast_pulse_s': {f'{baud}/{stop}': code.fast_pulse_s(baud, stop)
                             for baud in (4800, 9600) for stop in (1, 2)},
            'default_fast_pulse_s': code.fast_pulse_s()}


def lab_robots(code, spec=None):
    """LabRobots (anytime learning's robots): each trial's slip noise from (seed, stream, key)."""
    out = {}
    for stream, key in ((0, (2, 5, 17)), (1, (0, 0, 0))):
        robots = code.LabRobots(seeds=(3, 4), stream=stream)
        trial = robots.run_team(FROM_START[0], FROM_START[1], max_steps=60, key=key)
        out[f'stream_{stream}'] = {'fitness': trial.fitness, 'steps': trial.steps,
                                   'end_reason': trial.end_reason, 'paths': trial.paths,
                                   'gaits': trial.gaits, 'contact': trial.contact}
    return out


def tracker(code, spec=None):
    """The overhead tracker's view: seeded noise and a latency."""
    view = code.Tracker(noise=1.5, heading_noise=0.05, latency=0.1, seed=7)
    out = []
    for k in range(6):
        t = 0.05 * k
        released = view.capture(t, {'a': (t, (10.0 + k, 5.0, 0.1 * k)),
                                    'box': (t, (125.0, 125.0, 0.0))})
        out.append(sorted(released.items()))
    return out


def scenarios():
    """{name: function(code) -> data}: every scenario, one per lab and scenario of a lab."""
    out = {'config': config, 'lab_robots': lab_robots, 'tracker': tracker}
    for lab_name, spec in LABS.items():
        for scenario in SCENARIOS_OF_A_LAB:
            out[f'{lab_name}/{scenario.__name__}'] = (
                lambda code, s=scenario, spec=spec: s(code, spec))
    return out


def record(code, name):
    """Scenario `name` run on `code`, as JSON has it."""
    return json.loads(json.dumps(plain(scenarios()[name](code))))


def base_code():
    """The code at 93b9d2b: the lab in servobot_bridge, LabRobots in pal_evolver.anytime."""
    import importlib
    # modules of the old checkout, by name: this workspace has no servobot_bridge.lab, and the
    # lab's tests depend on no learner
    lab = importlib.import_module('servobot_bridge.lab')
    frames = importlib.import_module('servobot_bridge.frames')
    LabRobots = importlib.import_module('pal_evolver.anytime').LabRobots
    return types.SimpleNamespace(Lab=lab.Lab, LabConfig=lab.LabConfig, run_gaits=lab.run_gaits,
                                 run_team=lab.run_team, fast_pulse_s=lab.fast_pulse_s,
                                 Tracker=lab.Tracker, LabRobots=LabRobots,
                                 load_gait_table=frames.load_gait_table)


def current_code():
    """Today's servobot_lab."""
    from servobot_bridge import frames
    from servobot_lab import lab, lab_config, lab_robots, tracker
    return types.SimpleNamespace(Lab=lab.Lab, LabConfig=lab_config.LabConfig,
                                 run_gaits=lab.run_gaits, run_team=lab.run_team,
                                 fast_pulse_s=lab.fast_pulse_s, Tracker=tracker.Tracker,
                                 LabRobots=lab_robots.LabRobots,
                                 load_gait_table=frames.load_gait_table)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--code', choices=('base', 'current'), required=True,
                        help='base: the code at 93b9d2b (run in its checkout); current: '
                             "today's servobot_lab")
    parser.add_argument('-o', '--output', default=str(GOLDEN))
    options = parser.parse_args(argv)
    code = base_code() if options.code == 'base' else current_code()
    data = {name: record(code, name) for name in scenarios()}
    # one scenario a line: a diff names the scenarios that changed
    lines = [f'{json.dumps(name)}:{json.dumps(data[name], separators=(",", ":"))}'
             for name in sorted(data)]
    with open(options.output, 'w', encoding='utf-8') as stream:
        stream.write('{\n' + ',\n'.join(lines) + '\n}\n')
    print(f'wrote {options.output}: {len(data)} scenarios')


if __name__ == '__main__':
    main()
