"""`make bench`: run every package's benchmark and print its figures as `BENCH <name> <value>`.

Each module below has `main(argv)`; this runs them in turn, so one failing benchmark does not
hide the others' figures. A module that does not exist yet is skipped.
"""
import importlib
import sys
import traceback

MODULES = ('servobot_sim.bench', 'pal_evolver.bench', 'servobot_bridge.bench',
           'servobot_lab.lab_bench')


def main(argv):
    failed = []
    for name in MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name != name:
                raise
            continue
        try:
            module.main(argv)
        except Exception:  # noqa: BLE001 - report and go on to the next package's figures
            traceback.print_exc()
            failed.append(name)
        sys.stdout.flush()
    if failed:
        print(f'bench: failed in {", ".join(failed)}', file=sys.stderr)
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
