"""ROS messages as YAML, in the form `ros2 topic echo` prints them (no rosidl_runtime_py here),
and YAML into messages, as `ros2 topic pub` reads its values.

Works on any generated Python message class (fields from get_fields_and_field_types, or
__slots__ for classes without it) and on rosbags' deserialized dataclasses, so echo and bag
dumps print the same thing. No rclpy here.
"""
import array
import dataclasses
import importlib
import re

import numpy as np
import yaml


def field_names(msg):
    """The message's field names, in definition order."""
    getter = getattr(msg, 'get_fields_and_field_types', None)
    if getter is not None:
        return list(getter())
    if dataclasses.is_dataclass(msg):
        # rosbags' message classes also hold __msgtype__ and the constants (UPPER_CASE, with
        # a default) as dataclass fields; ROS 2 field names are lower case
        return [f.name for f in dataclasses.fields(msg) if not f.name.startswith('__')
                and not (f.name.isupper() and f.default is not dataclasses.MISSING)]
    slots = getattr(type(msg), '__slots__', ())
    return [s.lstrip('_') for s in slots if s != '_check_fields']


def is_message(value):
    return (hasattr(value, 'get_fields_and_field_types')
            or (dataclasses.is_dataclass(value) and not isinstance(value, type)))


def to_plain(value):
    """A message (or field value) as plain dicts, lists, numbers and strings."""
    if is_message(value):
        return {name: to_plain(getattr(value, name)) for name in field_names(value)}
    if isinstance(value, (bytes, bytearray)):
        # rclpy gives a `byte` field as bytes of length 1, byte[] as a list of them
        return value[0] if len(value) == 1 else list(value)
    if isinstance(value, np.ndarray):
        return [to_plain(v) for v in value.tolist()]
    if isinstance(value, (list, tuple, array.array)):
        return [to_plain(v) for v in value]
    if isinstance(value, np.generic):
        return value.item()
    return value


def to_yaml(msg):
    """The message as a YAML document (block style, fields in definition order)."""
    return yaml.dump(to_plain(msg), Dumper=yaml.SafeDumper, sort_keys=False, allow_unicode=True,
                     default_flow_style=False, width=10**9)



# a field's type as get_fields_and_field_types names it: 'int32', 'string<=8', 'pkg/Type',
# 'double[3]', 'sequence<pkg/Type>', 'sequence<uint8, 5>'
_KIND = re.compile(r'^(?:sequence<(?P<seq>[^,>]+)(?:, *(?P<most>\d+))?>|(?P<arr>.+)\[(?P<n>\d+)\]'
                   r'|(?P<one>.+))$')
_INTS = {f'{sign}int{bits}': ((-(2 ** (bits - 1)), 2 ** (bits - 1) - 1) if sign == '' else
                              (0, 2 ** bits - 1))
         for sign in ('', 'u') for bits in (8, 16, 32, 64)}
_INTS.update(byte=(0, 255), octet=(0, 255), char=(0, 255))


def _basic(value, base, where):
    """`value` checked (and converted) for the basic type `base`; ValueError naming the field."""
    def bad(expected):
        return ValueError(f'{where} = {value!r} is not {expected}')
    is_int = isinstance(value, int) and not isinstance(value, bool)
    if base == 'boolean':
        if not isinstance(value, bool):
            raise bad('a boolean (true or false)')
        return value
    if base in _INTS:
        low, high = _INTS[base]
        if base in ('byte', 'octet') and isinstance(value, bytes) and len(value) == 1:
            return value
        if not is_int or not low <= value <= high:
            raise bad(f'an integer in {low}..{high} ({base})')
        return bytes([value]) if base in ('byte', 'octet') else value
    if base in ('float', 'double', 'long double'):
        if not (is_int or isinstance(value, float)):
            raise bad(f'a number ({base})')
        return float(value)
    if base.startswith(('string', 'wstring')):
        if not isinstance(value, str):
            raise bad(f'a string ({base}; quote it in YAML)')
        most = base.partition('<=')[2]
        if most and len(value) > int(most):
            raise bad(f'a string of at most {most} characters')
        return value
    raise bad(f'settable here (field type {base})')


def _value(msg, key, value, kind, where):
    """The value to set field `key` (type `kind`) of `msg` to, from its YAML value."""
    form = _KIND.match(kind)
    base = form.group('seq') or form.group('arr') or form.group('one')
    nested = '/' in base
    if form.group('one'):
        return fill(getattr(msg, key), value, where) if nested else _basic(value, base, where)
    if not isinstance(value, list):
        raise ValueError(f'{where} must be a list ({kind}), got {value!r}')
    if form.group('n') and len(value) != int(form.group('n')):
        raise ValueError(f'{where} must have exactly {form.group("n")} items, got {len(value)}')
    if form.group('most') and len(value) > int(form.group('most')):
        raise ValueError(f'{where} must have at most {form.group("most")} items, got '
                         f'{len(value)}')
    if nested:
        package, name = base.split('/')[0], base.split('/')[-1]
        cls = getattr(importlib.import_module(f'{package}.msg'), name)
        return [fill(cls(), item, f'{where}[{i}]') for i, item in enumerate(value)]
    return [_basic(item, base, f'{where}[{i}]') for i, item in enumerate(value)]


def fill(msg, values, path=''):
    """Set the fields of `msg` from `values` (a mapping, as YAML gives it; None leaves the
    defaults), nested messages recursively, each value checked against its field's type (the
    generated classes check nothing unless ROS_PYTHON_CHECK_FIELDS is set). ValueError naming
    the field, its value and what it must be."""
    if values is None:
        return msg
    if not isinstance(values, dict):
        raise ValueError(f'{path or "the message"} must be a mapping of field: value, got '
                         f'{values!r}')
    fields = msg.get_fields_and_field_types()
    for key, value in values.items():
        where = f'{path}.{key}' if path else str(key)
        if key not in fields:
            raise ValueError(f'{where}: {type(msg).__name__} has no such field (fields: '
                             f'{", ".join(fields) or "none"})')
        try:
            setattr(msg, key, _value(msg, key, value, fields[key], where))
        except (AssertionError, TypeError) as err:   # what the class itself refuses
            reason = ' '.join(str(err).split()) or type(err).__name__
            raise ValueError(f'{where} = {value!r}: {reason}') from None
    return msg


def from_yaml(msg, text, what='VALUES'):
    """`msg` with its fields set from the YAML text (ros2 topic pub's form, e.g. "{data: true}");
    ValueError for text that is not YAML or does not fit the message."""
    try:
        values = yaml.safe_load(text) if text else None
    except yaml.YAMLError as err:
        mark = getattr(err, 'problem_mark', None)
        where = f' at column {mark.column + 1}' if mark is not None else ''
        raise ValueError(f'{what} {text!r} is not YAML: '
                         f'{getattr(err, "problem", None) or "parse error"}{where}') from None
    return fill(msg, values)
