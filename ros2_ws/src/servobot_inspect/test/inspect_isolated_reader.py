"""Read a bag in a process that has no servobot_msgs: only the bag's embedded definitions.

    python inspect_isolated_reader.py BAG_DIR

Prints one JSON object: whether servobot_msgs could be imported (it must not be), and each
topic's messages as plain values, decoded twice: by rosbags (AnyReader, no default typestore)
and by Foxglove's MCAP ros2msg decoder, file by file as metadata.yaml lists them. Uses nothing
from the workspace.
"""
import dataclasses
import importlib.util
import json
import pathlib
import sys

from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
import numpy as np
from rosbags.highlevel import AnyReader
import yaml


def plain(value):
    if isinstance(value, np.ndarray):
        return [plain(v) for v in value.tolist()]
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    if isinstance(value, (bytes, bytearray)):
        return list(value)
    if isinstance(value, (str, int, float, bool)) or value is None:
        return value
    if dataclasses.is_dataclass(value):  # rosbags: constants and __msgtype__ are fields too
        return {f.name: plain(getattr(value, f.name)) for f in dataclasses.fields(value)
                if not f.name.startswith('__')
                and not (f.name.isupper() and f.default is not dataclasses.MISSING)}
    return {name: plain(getattr(value, name)) for name in type(value).__slots__}  # mcap_ros2


def main(bag):
    bag = pathlib.Path(bag)
    result = {'servobot_msgs_spec': importlib.util.find_spec('servobot_msgs') is not None}
    try:
        import servobot_msgs  # noqa: F401
        result['servobot_msgs_import'] = 'imported'
    except ImportError as err:
        result['servobot_msgs_import'] = f'{type(err).__name__}: {err}'

    rosbags_out = {}
    with AnyReader([bag]) as reader:  # no default_typestore: embedded definitions only
        for connection, _, raw in reader.messages():
            msg = reader.deserialize(raw, connection.msgtype)
            rosbags_out.setdefault(connection.topic, []).append(plain(msg))
    result['rosbags'] = rosbags_out

    info = yaml.safe_load((bag / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    mcap_out = {}
    for name in info['relative_file_paths']:
        with open(bag / name, 'rb') as stream:
            reader = make_reader(stream, decoder_factories=[DecoderFactory()])
            for _, channel, _, decoded in reader.iter_decoded_messages(log_time_order=True):
                mcap_out.setdefault(channel.topic, []).append(plain(decoded))
    result['mcap'] = mcap_out
    print(json.dumps(result))


if __name__ == '__main__':
    main(sys.argv[1])
