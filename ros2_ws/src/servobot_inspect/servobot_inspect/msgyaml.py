"""ROS messages as YAML, in the form `ros2 topic echo` prints them (no rosidl_runtime_py here).

Works on any generated Python message class (fields from get_fields_and_field_types, or
__slots__ for classes without it) and on rosbags' deserialized dataclasses, so echo and bag
dumps print the same thing. No rclpy here.
"""
import array
import dataclasses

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
