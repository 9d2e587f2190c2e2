# Servo config of ServoBot a: what its Stamp firmware must know about its servos.
# stamp_firmware --servo-config servos_robot_a.yaml -o robot_a.bs2 writes its firmware; load
# that into robot a's Stamp (doc/hardware.md, "Hardware checklist"). Validated on load.
#
# invert: 12 characters in the paper's order (character 2*leg = that leg's vertical servo,
#   2*leg+1 its horizontal servo; legs 0, 2, 4 right, 1, 3, 5 left). 1 = this servo is mounted
#   mirror-image, so it gets the opposite pulse width: the Stamp sets its pins to
#   servos XOR invert. E.g. the left side's horizontal servos mounted mirror-image:
#   '000100010001'; its vertical ones: '001000100010'; both: '001100110011'. Check leg by leg.
# back_pulse_us / forward_pulse_us: the full-back and full-forward widths, even, 500..1500 and
#   1500..2500 us, at least 400 us apart. Measure them on a scope at P0..P11 and trim until
#   they are what the servos need (PULSOUT's overhead shifts them by ~0.1..0.3 ms).
# bumper_pin: the Stamp pin of the bumper switch, 12, 13 or 14 (switch to Vss, 10k pull-up).
#
# Defaults: no servo inverted, 1.0 ms and 2.0 ms, the bumper on P12. The virtual lab's robots
# are mounted this way.
invert: '000000000000'
back_pulse_us: 1000
forward_pulse_us: 2000
bumper_pin: 12
