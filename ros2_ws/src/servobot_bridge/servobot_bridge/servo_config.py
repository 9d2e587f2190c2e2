"""A robot's servo config: polarity (invert mask), the two pulse widths, the bumper pin (pure).

Real ServoBots differ: servos on one side are often mounted mirror-image, so "forward" and "lift"
need the opposite pulse width there, and PULSOUT's own overhead shifts both widths. These are
firmware constants, because the Stamp also needs them when it stands still on its own (link
lost) and because the widths are PULSOUT arguments: `stamp_firmware` writes a copy of the shipped
firmware with a robot's values, to be loaded into that robot's Stamp. The PC keeps sending the
paper's logical activations; the Stamp applies the mask (`OUTS = servos ^ InvertMask`).

Per-servo trims are not offered: they do not fit in a pulse (doc/hardware.md, "Timing budget",
gives the count).

    stamp_firmware --servo-config config/servos_robot_a.yaml -o robot_a.bs2
"""
import argparse
from dataclasses import dataclass
import pathlib
import re
import sys

import yaml

from servobot_sim import yaml_files
from servobot_sim.resources import config_file

from . import protocol
from .frames import bits_of, frame_from_bits, load_gait_table

FIRMWARE_FILE = 'servobot_receiver.bs2'
BACK_RANGE_US = (500, 1500)      # full back: hobby servos take about 0.5..1.5 ms there
FORWARD_RANGE_US = (1500, 2500)  # full forward: about 1.5..2.5 ms
MIN_SPAN_US = 400                # forward - back: the second timer PULSOUT stays positive
BUMPER_PINS = (12, 13, 14)       # free Stamp pins: P0..P11 drive servos, P15 is the timer
KEYS = {
    'invert': "12-character bit string in the paper's order: 1 = servo mounted mirror-image",
    'back_pulse_us': f'full-back pulse width, even, {BACK_RANGE_US[0]}..{BACK_RANGE_US[1]} us',
    'forward_pulse_us': (f'full-forward pulse width, even, {FORWARD_RANGE_US[0]}..'
                         f'{FORWARD_RANGE_US[1]} us'),
    'bumper_pin': f'Stamp pin of the bumper switch, one of {", ".join(map(str, BUMPER_PINS))}',
}


@dataclass(frozen=True)
class ServoConfig:
    """One robot's servos as its firmware drives them."""
    invert: int = 0                                   # bit i set: servo i mirror-image
    back_pulse_us: int = protocol.BACK_PULSE_US
    forward_pulse_us: int = protocol.FORWARD_PULSE_US
    bumper_pin: int = 12
    source: str = 'defaults'

    def pins(self, servos: int) -> int:
        """What the Stamp's pins get for the logical activation `servos`."""
        return servos ^ self.invert

    @property
    def back_units(self) -> int:
        return self.back_pulse_us // 2

    @property
    def forward_units(self) -> int:
        return self.forward_pulse_us // 2

    def describe(self) -> str:
        return (f'invert {bits_of(self.invert)}, full back {self.back_pulse_us} us, full '
                f'forward {self.forward_pulse_us} us, bumper on P{self.bumper_pin}')


def _width(data, key, low, high, source):
    value = data.get(key, getattr(ServoConfig, key))
    if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high \
            or value % 2:
        raise ValueError(f'{source}: {key} = {value!r} must be an even integer in '
                         f'{low}..{high} us (PULSOUT counts 2 us units)')
    return value


def servo_config_from_dict(data, source: str = 'servo config') -> ServoConfig:
    """Validate a servo config mapping; ValueError names the key and its allowed range."""
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise ValueError(f'{source}: must be a mapping with keys {", ".join(KEYS)}')
    for key in data:
        if key not in KEYS:
            raise ValueError(f'{source}: unknown key {key!r} (allowed: {", ".join(KEYS)})')
    invert = frame_from_bits(data['invert'], f'{source}: invert') if 'invert' in data else 0
    back = _width(data, 'back_pulse_us', *BACK_RANGE_US, source)
    forward = _width(data, 'forward_pulse_us', *FORWARD_RANGE_US, source)
    if forward - back < MIN_SPAN_US:
        raise ValueError(f'{source}: forward_pulse_us - back_pulse_us = {forward - back} us must '
                         f'be at least {MIN_SPAN_US} us (the firmware times the second width '
                         f'from the first, less {protocol.EDGE_UNITS * 2} us of overhead)')
    pin = data.get('bumper_pin', ServoConfig.bumper_pin)
    if isinstance(pin, bool) or pin not in BUMPER_PINS:
        raise ValueError(f'{source}: bumper_pin = {pin!r} must be one of '
                         f'{", ".join(map(str, BUMPER_PINS))} (P0..P11 drive the servos, P15 '
                         'times the pulse)')
    return ServoConfig(invert, back, forward, pin, source)


def robot_config_file(robot: str) -> pathlib.Path:
    return pathlib.Path(config_file('servobot_bridge', f'servos_robot_{robot}.yaml'))


def load_servo_config(path=None, robot: str = 'a') -> ServoConfig:
    """Load and validate a servo config YAML; None = the shipped one of `robot`."""
    path = pathlib.Path(path) if path else robot_config_file(robot)
    try:
        text = yaml_files.read_bytes(path)
    except OSError as exc:
        raise ValueError(f'servo config {path}: cannot read: {exc.strerror or exc}') from None
    try:
        data = yaml_files.load(text)
    except yaml.YAMLError as exc:
        raise ValueError(f'{path.name}: not valid YAML: {yaml_files.describe(exc)}') from None
    return servo_config_from_dict(data, path.name)


# --- the firmware of one robot

def firmware_template() -> str:
    share = pathlib.Path(config_file('servobot_bridge', 'tripod_gait.yaml')).parent.parent
    for candidate in (share / 'firmware' / FIRMWARE_FILE,
                      pathlib.Path(__file__).resolve().parent.parent / 'firmware' / FIRMWARE_FILE):
        if candidate.exists():
            return candidate.read_text()
    raise ValueError(f'{FIRMWARE_FILE} not found (is servobot_bridge installed?)')


def _set_constant(text, name, value):
    pattern = re.compile(rf'^({re.escape(name)}\s+(?:CON|PIN)\s+)(\S+)', re.M)
    text, count = pattern.subn(lambda m: m.group(1) + value, text)
    if count != 1:
        raise ValueError(f'firmware: constant {name} found {count} times, expected once')
    return text


def firmware_for(config: ServoConfig, template: str = None,
                 baud: int = protocol.DEFAULT_BAUD, robot: str = 'a') -> str:
    """The receiver firmware of `robot` ('a', 'b': its [robot] id) with its [servo] constants,
    at `baud`."""
    if robot not in protocol.ROBOT_IDS:
        raise ValueError(f'robot = {robot!r} must be a or b')
    text = firmware_template() if template is None else template
    text = _set_constant(text, 'Baud', str(protocol.BAUDMODES[protocol.check_baud(baud)]))
    text = _set_constant(text, 'IdleSeq', f'${protocol.idle_seq(robot):02X}')
    stand_still = load_gait_table().stand_still
    text = _set_constant(text, 'InvertMask', '%' + bits_of(config.invert))
    text = _set_constant(text, 'BackUnits', str(config.back_units))
    text = _set_constant(text, 'FwdUnits', str(config.forward_units))
    text = _set_constant(text, 'StandPins', '%' + bits_of(config.pins(stand_still)))
    text = _set_constant(text, 'BumperPin', str(config.bumper_pin))
    note = (f"'   Generated by stamp_firmware for robot {robot} from {config.source}: "
            f'{config.describe()}, {baud} baud.\n')
    marker = "' {$STAMP BS2}"
    return text.replace(marker, note + marker, 1)


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog='stamp_firmware',
        description="Write the Stamp receiver firmware for one robot: the shipped "
                    "servobot_receiver.bs2 with the servo config's invert mask, pulse widths and "
                    'bumper pin. Load the result with the BASIC Stamp Editor.')
    parser.add_argument('--servo-config', metavar='FILE',
                        help='servo config YAML (default: the shipped one of --robot)')
    parser.add_argument('--robot', choices=('a', 'b'), default='a',
                        help='robot whose firmware this is (its id in every status while '
                             'it holds no frame; the bridge checks it) and whose shipped servo '
                             'config to use (default a)')
    parser.add_argument('--baud', type=int, default=protocol.DEFAULT_BAUD,
                        help="the Stamp's baud rate, as the bridge's --baud: 4800 or 9600 "
                             '(default 9600)')
    parser.add_argument('-o', '--output', metavar='FILE', help='write here (default: stdout)')
    args = parser.parse_args(argv)
    try:
        protocol.check_baud(args.baud, '--baud')
        config = load_servo_config(args.servo_config, args.robot)
        text = firmware_for(config, baud=args.baud, robot=args.robot)
        if args.output:
            pathlib.Path(args.output).write_text(text)
        else:
            sys.stdout.write(text)
    except ValueError as exc:
        print(f'stamp_firmware: {exc}', file=sys.stderr)
        return 2
    except OSError as exc:
        print(f'stamp_firmware: cannot write {args.output}: {exc.strerror or exc}',
              file=sys.stderr)
        return 2
    if args.output:
        print(f'stamp_firmware: {args.output}: robot {args.robot}, {config.describe()}, '
              f'{args.baud} baud',
              file=sys.stderr)
    return 0


if __name__ == '__main__':
    sys.exit(main())
