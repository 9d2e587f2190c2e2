"""`./launch PKG FILE.launch.xml [name:=value ...]`: what `ros2 launch` does, on the pip path.

Starts every <node> of the file (tools/launchfile.py reads it, the same subset `ros2 launch`
accepts), each as its own process with the command line launch_ros would give it, and prefixes
each line of output with the node's name. Like `ros2 launch`: a node that exits does not stop
the others, unless it has on_exit="shutdown" (the workspace's files give it to every node the
graph needs); a node that dies is named with its last line, its error. Ctrl-C (or SIGTERM)
sends SIGINT to every node, then SIGTERM after 10 s, then SIGKILL after 5 more.

Exit status: 0 when every node exited 0 (or was stopped by a signal we sent and then exited
cleanly); otherwise the first non-zero status of a node; 2 for a bad file or argument.
"""
import argparse
import os
import pathlib
import signal
import subprocess
import sys
import tempfile
import threading
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from launchfile import (  # noqa: E402
    LaunchError,
    display_name,
    find_launch_file,
    load,
    node_command,
    parse_overrides,
)

# a node we stopped may exit by the signal (negative) or 130: both are clean stops
STOPPED = (-signal.SIGINT, 130, -signal.SIGTERM)
SIGINT_GRACE = 10.0
SIGTERM_GRACE = 5.0


def _say(text):
    print(f'[launch] {text}', file=sys.stderr, flush=True)


class Child:
    def __init__(self, spec, command, label):
        self.spec = spec
        self.label = label
        self.popen = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                      stdin=subprocess.DEVNULL, start_new_session=True)
        self.signalled = False
        self.last_line = ''   # its error, when it dies: a node's last word is its reason
        self.reader = threading.Thread(target=self._relay, daemon=True)
        self.reader.start()

    def _relay(self):
        for raw in iter(self.popen.stdout.readline, b''):
            line = raw.decode(errors='replace').rstrip('\n')
            if line.strip():
                self.last_line = line.strip()
            sys.stdout.write(f'[{self.label}] {line}\n')
            sys.stdout.flush()

    def signal(self, signum):
        if self.popen.poll() is None:
            self.signalled = True
            try:
                os.killpg(self.popen.pid, signum)
            except ProcessLookupError:
                pass


def build_parser():
    parser = argparse.ArgumentParser(
        prog='./launch', description='Start the nodes of a ROS 2 XML launch file without the '
        'launch package (ros2 launch PKG FILE on a full install).')
    parser.add_argument('package', metavar='PKG',
                        help='a package, or the path of a launch file (then no FILE)')
    parser.add_argument('arguments', nargs='*', metavar='FILE.launch.xml [name:=value')
    parser.add_argument('-s', '--show-args', action='store_true',
                        help='print the launch arguments and their defaults, then exit')
    parser.add_argument('-p', '--print', dest='dry_run', action='store_true',
                        help="print each node's command line, then exit")
    return parser


def main(argv=None):
    args = build_parser().parse_args(argv)
    try:
        # `ros2 launch PKG FILE [args]` or `ros2 launch PATH [args]`
        if pathlib.Path(args.package).is_file():
            path, overrides = pathlib.Path(args.package), args.arguments
        elif not args.arguments:
            raise LaunchError(f'no launch file given for package {args.package!r} (usage: '
                              './launch PKG FILE.launch.xml [name:=value ...])')
        else:
            path = find_launch_file(args.package, args.arguments[0])
            overrides = args.arguments[1:]
        launch = load(path, parse_overrides(overrides),
                      lenient=args.show_args)
        if args.show_args:
            for name, (default, description) in launch.args.items():
                shown = 'required' if default is None else f'default: {default!r}'
                print(f"'{name}': {description or '(no description)'} ({shown})")
            return 0
    except LaunchError as err:
        print(f'launch: {" ".join(str(err).split())}', file=sys.stderr)
        return 2
    # the <param name value> files live as long as the nodes, as launch_ros' do
    with tempfile.TemporaryDirectory(prefix='servobot-launch-') as params_dir:
        try:
            commands = [(spec, node_command(spec, params_dir)) for spec in launch.nodes]
        except LaunchError as err:
            print(f'launch: {" ".join(str(err).split())}', file=sys.stderr)
            return 2
        if args.dry_run:
            for _spec, command in commands:
                print(' '.join(command))
            return 0
        if not commands:
            _say(f'{path.name} starts no node with these arguments')
            return 0
        return run(commands)


def run(commands):
    stop = threading.Event()
    received = []

    def on_signal(signum, frame):
        received.append(signum)
        stop.set()

    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)
    children = []
    labels = {}
    for spec, command in commands:
        # the node's full name (robot_a/stamp_bridge): two bridges' lines stay apart
        label = display_name(spec)
        if spec.namespace.strip('/'):
            label = f'{spec.namespace.strip("/")}/{label}'
        labels[label] = labels.get(label, 0) + 1
        if labels[label] > 1:
            label = f'{label}-{labels[label]}'
        child = Child(spec, command, label)
        _say(f'process started with pid [{child.popen.pid}]: {label}')
        children.append(child)
    code = 0
    reported = set()
    while True:
        for child in children:
            status = child.popen.poll()
            if status is None or child in reported:
                continue
            reported.add(child)
            if status != 0 and not (child.signalled and status in STOPPED):
                child.reader.join(timeout=2.0)   # its last line, its error, is read
                error = f': {child.last_line}' if child.last_line else ''
                _say(f'process has died [pid {child.popen.pid}, exit code {status}]: '
                     f'{child.label}{error}')
                code = code or status
            else:
                _say(f'process has finished cleanly [pid {child.popen.pid}]: {child.label}')
            if child.spec.on_exit == 'shutdown' and not stop.is_set():
                _say(f'{child.label} exited and has on_exit="shutdown": stopping the others '
                     '(shutting the launch down)')
                stop.set()
        if len(reported) == len(children):
            break
        if stop.is_set():
            shutdown(children)
            continue
        time.sleep(0.05)
    for child in children:
        child.reader.join(timeout=2.0)
        status = child.popen.returncode
        if child.signalled and status not in (0, *STOPPED) and not code:
            code = 1
    return code


def shutdown(children):
    live = [c for c in children if c.popen.poll() is None]
    if not live:
        return
    _say('stopping: SIGINT to every node')
    for child in live:
        child.signal(signal.SIGINT)
    for signum, grace in ((signal.SIGTERM, SIGINT_GRACE), (signal.SIGKILL, SIGTERM_GRACE)):
        deadline = time.monotonic() + grace
        while time.monotonic() < deadline and any(c.popen.poll() is None for c in live):
            time.sleep(0.05)
        stubborn = [c for c in live if c.popen.poll() is None]
        if not stubborn:
            return
        _say(f'{", ".join(c.label for c in stubborn)} still running: '
             f'{signal.Signals(signum).name}')
        for child in stubborn:
            child.signal(signum)
    for child in live:
        child.popen.wait()


if __name__ == '__main__':
    sys.exit(main())
