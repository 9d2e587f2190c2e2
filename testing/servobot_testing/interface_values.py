"""Deterministic, non-default values for every field of a ROS message, for round-trip tests.

Both sides of a cross-process test compute the same values from the type and a seed, so a field
that the transport drops or corrupts shows up as a difference.
"""
import array
import importlib

import numpy as np

INTERFACES = {
    'msg': ['Gene', 'Chromosome', 'Team', 'GenerationStats', 'GaitCommand', 'RobotState',
            'ArenaState', 'ActivationFrame', 'PlanarPose', 'GaitCycle'],
    'srv': ['RunTrial', 'StartRun', 'PlaceLab', 'RunGaits'],
    'action': ['RunTeam'],
}
SERVED = ('RunTrial_Request', 'RunTrial_Response')  # crosses as a real service call

_INT_LIMITS = {
    'octet': 255, 'uint8': 255, 'int8': 127, 'char': 127, 'uint16': 65535, 'int16': 32767,
    'uint32': 2 ** 32 - 1, 'int32': 2 ** 31 - 1, 'uint64': 2 ** 64 - 1, 'int64': 2 ** 63 - 1,
}


def message_classes():
    """(name, class) of every message type of servobot_msgs, service and action parts included."""
    msg = importlib.import_module('servobot_msgs.msg')
    srv = importlib.import_module('servobot_msgs.srv')
    action = importlib.import_module('servobot_msgs.action')
    out = [(name, getattr(msg, name)) for name in INTERFACES['msg']]
    for name in INTERFACES['srv']:
        service = getattr(srv, name)
        out += [(name + '_Request', service.Request), (name + '_Response', service.Response)]
    for name in INTERFACES['action']:
        kind = getattr(action, name)
        out += [(f'{name}_{part}', getattr(kind, part)) for part in ('Goal', 'Result', 'Feedback')]
    return out


def fill(cls, seed):
    """An instance of `cls` with every field set from `seed`."""
    msg = cls()
    for i, (field, slot_type) in enumerate(zip(cls.get_fields_and_field_types(),
                                               cls.SLOT_TYPES)):
        setattr(msg, field, _value(slot_type, seed * 31 + i + 1))
    return msg


def _value(slot_type, seed):
    kind = type(slot_type).__name__
    if kind == 'BasicType':
        return _basic(slot_type.typename, seed)
    if kind in ('UnboundedString', 'BoundedString'):
        return f's{seed}'
    if kind == 'NamespacedType':
        module = importlib.import_module('.'.join(slot_type.namespaces))
        return fill(getattr(module, slot_type.name), seed)
    if kind in ('Array', 'BoundedSequence', 'UnboundedSequence'):
        size = slot_type.size if kind == 'Array' else 3 + seed % 5
        if kind == 'BoundedSequence':
            size = min(size, slot_type.maximum_size)
        return [_value(slot_type.value_type, seed * 7 + j) for j in range(size)]
    raise TypeError(f'unhandled slot type {slot_type!r}')


def _basic(typename, seed):
    if typename == 'boolean':
        return seed % 2 == 1
    if typename in ('float', 'double'):
        return float(seed % 1000) + 0.25
    if typename == 'octet':
        return bytes([seed % 256])
    return seed % (_INT_LIMITS[typename] + 1)


def differences(expected, actual, path=''):
    """List of 'path: expected != actual' for every leaf field that differs."""
    if hasattr(expected, 'get_fields_and_field_types'):
        out = []
        for field in expected.get_fields_and_field_types():
            out += differences(getattr(expected, field), getattr(actual, field),
                               f'{path}.{field}' if path else field)
        return out
    if isinstance(expected, (list, tuple, array.array, np.ndarray)):
        expected, actual = list(expected), list(actual)
        if len(expected) != len(actual):
            return [f'{path}: length {len(expected)} != {len(actual)}']
        out = []
        for j, (e, a) in enumerate(zip(expected, actual)):
            out += differences(e, a, f'{path}[{j}]')
        return out
    return [] if expected == actual else [f'{path}: {expected!r} != {actual!r}']
