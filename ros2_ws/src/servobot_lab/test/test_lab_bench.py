"""The lab's benchmark module runs and prints its figures (no timing is asserted here)."""
import math
import subprocess
import sys

import pytest

pytestmark = pytest.mark.slow   # a few seconds of compiled pulses and a calibration


def test_lab_bench_prints_its_figures():
    proc = subprocess.run([sys.executable, '-m', 'servobot_lab.lab_bench',
                           '--skip-serial-calibration', '--some-other-package-option'],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    figures = dict(line.split()[1:3] for line in proc.stdout.splitlines()
                   if line.startswith('BENCH '))
    assert set(figures) == {'lab_pulses_per_s', 'lab_realtime_factor',
                            'lab_pulse_call_pulses_per_s', 'lab_trial_pulses_per_s',
                            'calibrate_in_process_wall_s', 'calibrate_walking_s'}
    for name, value in figures.items():
        assert math.isfinite(float(value)) and float(value) > 0, name
    # the floor: 32 gaits x 3 runs x 5 cycles x 29 pulses at the Stamp's 25 ms
    assert float(figures['calibrate_walking_s']) == pytest.approx(348.0)
