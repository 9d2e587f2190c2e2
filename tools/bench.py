"""`make bench`: run every package's benchmark and print its figures as `BENCH <name> <value>`.

Each package that has figures provides a module `<package>.bench` with `main(argv)`; this runs
them in turn, so one failing benchmark does not hide the others' figures.
"""
import importlib
import sys
import traceback

PACKAGES = ('servobot_sim', 'pal_evolver', 'servobot_bridge')


def main(argv):
    failed = []
    for package in PACKAGES:
        try:
            module = importlib.import_module(f'{package}.bench')
        except ModuleNotFoundError as exc:
            if exc.name != f'{package}.bench':
                raise
            continue
        try:
            module.main(argv)
        except Exception:  # noqa: BLE001 - report and go on to the next package's figures
            traceback.print_exc()
            failed.append(package)
        sys.stdout.flush()
    if failed:
        print(f'bench: failed in {", ".join(failed)}', file=sys.stderr)
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
