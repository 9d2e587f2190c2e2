"""`make bench` figures for the bridge: frame-clock jitter on the pty link.

Runs the real stamp_bridge process (walking gait 16) against the Stamp emulator and measures,
at the emulator's receive side, how far each frame period deviates from 25 ms over 1,000 frames
(25 s). Prints `BENCH bridge_jitter_p50_ms`, `..._p99_ms` and `..._max_ms`; the target is p99
within 2 ms. Every period counts, including a pulse lost to a retry (a 50 ms period).
"""
import argparse
import os
import signal
import subprocess
import sys
import tempfile

import numpy as np

from . import protocol
from .emulator import StampEmulator
from .frames import load_gait_table

WARMUP = 40   # frames skipped while the bridge starts up
EMULATOR_PRIORITY = 20   # the real Stamp's timing is not the PC's load; nor is the emulator's


def jitter_ms(t_sync) -> np.ndarray:
    """|period - 25 ms| of consecutive frames, in ms."""
    periods = np.diff(np.asarray(t_sync, dtype=float))
    return np.abs(periods - protocol.PULSE_PERIOD) * 1000


def main(argv=None):
    parser = argparse.ArgumentParser(prog='servobot_bridge.bench', description=__doc__)
    parser.add_argument('--frames', type=int, default=1000, help='periods measured (1000)')
    args, _ = parser.parse_known_args(argv)   # tools/bench.py passes every package the argv
    table = load_gait_table()
    with tempfile.TemporaryDirectory(prefix='servobot-bench-') as tmp:
        emulator = StampEmulator(link=os.path.join(tmp, 'stamp'), stand_still=table.stand_still,
                                 realtime_priority=EMULATOR_PRIORITY).start()
        log = open(os.path.join(tmp, 'bridge.log'), 'w')
        bridge = subprocess.Popen(
            [sys.executable, '-m', 'servobot_bridge.bridge_node', '--port', emulator.link,
             '--gait', '16', '--repetitions', '31', '--command-timeout', '60'],
            stdout=log, stderr=log)
        try:
            need = WARMUP + args.frames + 1
            if not emulator.wait_frames(need, need * protocol.PULSE_PERIOD * 2 + 30):
                raise RuntimeError(f'only {len(emulator.frames)} of {need} frames arrived; '
                                   f'bridge log: {open(log.name).read()[-2000:]}')
        finally:
            bridge.send_signal(signal.SIGINT)
            try:
                bridge.wait(10)
            except subprocess.TimeoutExpired:
                bridge.kill()
                bridge.wait()
            log.close()
            emulator.stop()
    frames = emulator.frames[WARMUP:WARMUP + args.frames + 1]
    deviation = jitter_ms([f.t_sync for f in frames])
    print(f'BENCH bridge_jitter_p50_ms {np.percentile(deviation, 50):.3f}')
    print(f'BENCH bridge_jitter_p99_ms {np.percentile(deviation, 99):.3f}')
    print(f'BENCH bridge_jitter_max_ms {deviation.max():.3f}')
    print(f'BENCH bridge_periods_over_2ms_pct {100 * np.mean(deviation > 2):.2f}')
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
