"""`make bench` figures for the virtual lab: the leg model's speed and a full lab calibration.

    BENCH lab_pulses_per_s           the leg model (leg_model._walk, numba), one robot, one core:
                                     pulses per second over a mixed gait sequence; real time is
                                     40 pulses/s, the target 40,000 (1000x real time)
    BENCH lab_realtime_factor        the same as a multiple of the Stamp's real pulse rate
    BENCH lab_pulse_call_pulses_per_s  one LegModel.pulse() call per pulse (the lab node's path)
    BENCH lab_trial_pulses_per_s     an in-process team trial (lab.run_team: both robots, the
                                     contact rules once per pulse, the controllers): robot pulses
                                     per second
    BENCH calibrate_wall_s           a full calibration (32 gaits, calibrate's defaults) of lab
                                     robot A through a stamp_bridge process on the lab's pty,
                                     placed by lab/place, poses from the tracker topic
    BENCH calibrate_walking_s        beside it, the floor: the time the robot walks in it (every
                                     gait cycle at the Stamp's pulse period); the rest is resting
                                     between runs (0.5 s) and waiting for a cycle boundary
    BENCH calibrate_in_process_wall_s  the same calibration through the in-process fast path
"""
import argparse
import os
import signal
import subprocess
import sys
import tempfile
import time

import numpy as np

from servobot_bridge import frames
from servobot_sim import genes

from . import calibrate, lab, leg_model

PULSES = 200_000


def _gait_sequence(table, pulses):
    gaits = [16, 1, 31, 8, 24, 0, 12, 20]
    cycle = [s for g in gaits for s in table.cycle(g)]
    reps = pulses // len(cycle) + 1
    return np.array((cycle * reps)[:pulses], dtype=np.int64)


def leg_model_speed(pulses=PULSES):
    table = frames.load_gait_table()
    params = leg_model.robot_params(robot='a')
    model = leg_model.LegModel(params, rest=table.stand_still)
    sequence = _gait_sequence(table, pulses)
    model.walk(sequence[:100], 0.025)   # compile / load the cache first
    t0 = time.perf_counter()
    model.walk(sequence, 0.025)
    walk_rate = pulses / (time.perf_counter() - t0)
    calls = min(pulses, 50_000)
    t0 = time.perf_counter()
    for servos in sequence[:calls].tolist():
        model.pulse(servos, 0.025)
    call_rate = calls / (time.perf_counter() - t0)
    return walk_rate, call_rate


def trial_speed(trials=5):
    chromosome_a = genes.genes_from_cycles([(16, 5), (20, 3), (12, 3)] + [(0, 0)] * 6,
                                           [(16, 31)] + [(0, 0)] * 8)
    chromosome_b = genes.genes_from_cycles([(24, 2), (16, 6), (10, 2)] + [(0, 0)] * 6,
                                           [(14, 31)] + [(0, 0)] * 8)
    the_lab = lab.Lab()
    lab.run_team(the_lab, chromosome_a, chromosome_b, max_steps=2)
    pulses = 0
    t0 = time.perf_counter()
    for _ in range(trials):
        trial = lab.run_team(the_lab, chromosome_a, chromosome_b)
        pulses += 2 * 29 * trial.steps
    return pulses / (time.perf_counter() - t0)


def serial_calibration(tmp):
    """Wall time of a full calibration through virtual_lab + stamp_bridge (real time)."""
    link = os.path.join(tmp, 'stamp-a')
    logs = [open(os.path.join(tmp, name), 'w') for name in ('lab.log', 'bridge.log')]
    env = dict(os.environ, PYTHONUNBUFFERED='1')
    lab_proc = subprocess.Popen([sys.executable, '-m', 'servobot_lab.lab_node', '--link-a',
                                 link], stdout=logs[0], stderr=logs[0], env=env)
    bridge = None
    try:
        deadline = time.monotonic() + 60
        while not os.path.islink(link) and time.monotonic() < deadline:
            time.sleep(0.1)
        bridge = subprocess.Popen([sys.executable, '-m', 'servobot_bridge.bridge_node',
                                   '--port', link, '--robot', 'a'], stdout=logs[1],
                                  stderr=logs[1], env=env)
        t0 = time.monotonic()
        proc = subprocess.run([sys.executable, '-m', 'servobot_lab.calibrate_cli', '--lab',
                               '-o', os.path.join(tmp, 'table.yaml'), '--timeout', '60'],
                              capture_output=True, text=True, timeout=3600, cwd=tmp)
        wall = time.monotonic() - t0
        if proc.returncode != 0:
            raise RuntimeError(f'calibrate failed: {proc.stderr[-2000:]}')
        return wall
    finally:
        for p in (bridge, lab_proc):
            if p is not None and p.poll() is None:
                p.send_signal(signal.SIGINT)
                try:
                    p.wait(10)
                except subprocess.TimeoutExpired:
                    p.kill()
                    p.wait()
        for log in logs:
            log.close()


def main(argv=None):
    parser = argparse.ArgumentParser(prog='servobot_lab.lab_bench', description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--skip-serial-calibration', action='store_true',
                        help='leave out calibrate_wall_s (about 6 minutes of real time)')
    args, _ = parser.parse_known_args(argv)   # tools/bench.py passes every package the argv
    walk_rate, call_rate = leg_model_speed()
    real_rate = 1.0 / lab.fast_pulse_s()
    print(f'BENCH lab_pulses_per_s {walk_rate:.0f}')
    print(f'BENCH lab_realtime_factor {walk_rate / real_rate:.0f}')
    print(f'BENCH lab_pulse_call_pulses_per_s {call_rate:.0f}')
    print(f'BENCH lab_trial_pulses_per_s {trial_speed():.0f}', flush=True)
    t0 = time.perf_counter()
    calibrate.calibrate_lab('a')
    print(f'BENCH calibrate_in_process_wall_s {time.perf_counter() - t0:.2f}', flush=True)
    walking = (len(calibrate.GAITS) * calibrate.REPETITIONS * calibrate.CYCLES
               * frames.PULSES_PER_CYCLE * lab.fast_pulse_s())
    if not args.skip_serial_calibration:
        with tempfile.TemporaryDirectory(prefix='servobot-lab-bench-') as tmp:
            print(f'BENCH calibrate_wall_s {serial_calibration(tmp):.1f}')
    print(f'BENCH calibrate_walking_s {walking:.1f}')
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
