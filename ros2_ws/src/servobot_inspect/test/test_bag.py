"""BagWriter without a ROS graph: split files, merges, metadata.yaml, and crash states."""
import pathlib
import shutil

from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
import pytest
from rclpy.serialization import serialize_message
from rosbags.highlevel import AnyReader
from rosbags.interfaces import (
    Qos,
    QosDurability,
    QosHistory,
    QosLiveliness,
    QosReliability,
    QosTime,
)
from rosbags.rosbag2 import Reader
import yaml

from servobot_inspect.bag import BagError, BagWriter, Topic
from servobot_inspect.msgdefs import DefinitionStore
from servobot_inspect.msgyaml import to_plain
from servobot_testing.inspect_samples import KINDS, make, same

INFINITE = QosTime(9223372036, 854775807)
LATCHED = Qos(QosHistory.UNKNOWN, 0, QosReliability.RELIABLE, QosDurability.TRANSIENT_LOCAL,
              INFINITE, INFINITE, QosLiveliness.AUTOMATIC, INFINITE, False)


class Clock:
    def __init__(self):
        self.now = 0.0

    def __call__(self):
        return self.now


@pytest.fixture(scope='module')
def definitions():
    return DefinitionStore()


def new_writer(path, definitions, kinds=('stats', 'team'), **kwargs):
    # the flusher thread is kept out of the way; the tests flush by hand
    kwargs.setdefault('flush_interval', 3600)
    writer = BagWriter(path, **kwargs)
    for kind in kinds:
        topic, msgtype = KINDS[kind][:2]
        writer.add_topic(Topic(topic, definitions.get(msgtype),
                               [LATCHED] if kind == 'team' else []))
    return writer


def write(writer, kind, i):
    writer.write(KINDS[kind][0], 1_000_000_000 * (i + 1) + ord(kind[0]),
                 serialize_message(make(kind, i)))


def read(path):
    """{topic: [plain message]} with rosbags' reader, from the embedded definitions only."""
    out = {}
    with AnyReader([pathlib.Path(path)]) as reader:
        for connection, _, raw in reader.messages():
            msg = reader.deserialize(raw, connection.msgtype)
            out.setdefault(connection.topic, []).append(to_plain(msg))
    return out


def expected(kind, indices):
    return [to_plain(make(kind, i)) for i in indices]


def test_each_flush_is_a_closed_file_listed_in_metadata(tmp_path, definitions):
    writer = new_writer(tmp_path / 'bag', definitions)
    for i in range(5):
        write(writer, 'stats', i)
    write(writer, 'team', 0)
    writer.flush()
    for i in range(5, 8):
        write(writer, 'stats', i)
    writer.flush()
    writer.flush()  # nothing new: no file
    assert writer.files == ['bag_0-00000.mcap', 'bag_0-00001.mcap']
    got = read(tmp_path / 'bag')
    assert same(got['/generation_stats'], expected('stats', range(8)))
    assert same(got['/elite_team'], expected('team', [0]))
    writer.close()
    # closed: the segment's files became one, nothing else is left in the directory
    assert sorted(p.name for p in (tmp_path / 'bag').iterdir()) == ['bag_0.mcap',
                                                                   'metadata.yaml']
    got = read(tmp_path / 'bag')
    assert same(got['/generation_stats'], expected('stats', range(8)))


def test_metadata_is_rosbag2_version_9(tmp_path, definitions):
    with new_writer(tmp_path / 'bag', definitions) as writer:
        for i in range(3):
            write(writer, 'stats', i)
        write(writer, 'team', 0)
    info = yaml.safe_load((tmp_path / 'bag' / 'metadata.yaml').read_text())
    info = info['rosbag2_bagfile_information']
    assert info['version'] == 9 and info['storage_identifier'] == 'mcap'
    assert info['relative_file_paths'] == ['bag_0.mcap']
    assert info['message_count'] == 4
    assert info['starting_time']['nanoseconds_since_epoch'] == 1_000_000_000 + ord('s')
    assert info['duration']['nanoseconds'] == 2_000_000_000
    assert info['files'] == [{'path': 'bag_0.mcap',
                              'starting_time': {'nanoseconds_since_epoch': 1_000_000_115},
                              'duration': {'nanoseconds': 2_000_000_000},
                              'message_count': 4}]
    topics = {t['topic_metadata']['name']: t for t in info['topics_with_message_count']}
    team = topics['/elite_team']
    assert team['message_count'] == 1
    assert team['topic_metadata']['type'] == 'servobot_msgs/msg/Team'
    assert team['topic_metadata']['serialization_format'] == 'cdr'
    assert team['topic_metadata']['type_description_hash'] == definitions.installed_hash(
        'servobot_msgs/msg/Team')
    assert team['topic_metadata']['offered_qos_profiles'][0]['durability'] == 'transient_local'
    assert isinstance(info['custom_data'], dict) and info['ros_distro']
    assert info['compression_format'] == '' and info['compression_mode'] == ''
    # rosbags' own directory reader agrees, QoS included
    with Reader(tmp_path / 'bag') as reader:
        assert reader.message_count == 4
        qos = {c.topic: c.ext.offered_qos_profiles for c in reader.connections}
        assert qos['/elite_team'] == [LATCHED]


def test_segments_merge_in_order_while_recording(tmp_path, definitions):
    clock = Clock()
    writer = new_writer(tmp_path / 'bag', definitions, segment_seconds=10, clock=clock)
    i = 0
    for second in range(25):
        clock.now = float(second)
        write(writer, 'stats', i)
        i += 1
        writer.flush()
    writer.close()
    files = writer.files
    assert files == ['bag_0.mcap', 'bag_1.mcap', 'bag_2.mcap']
    assert same(read(tmp_path / 'bag')['/generation_stats'], expected('stats', range(25)))
    counts = [e['message_count'] for e in yaml.safe_load(
        (tmp_path / 'bag' / 'metadata.yaml').read_text())['rosbag2_bagfile_information']['files']]
    assert counts == [11, 11, 3]


def test_every_file_is_complete_mcap_that_foxglove_decoder_reads(tmp_path, definitions):
    writer = new_writer(tmp_path / 'bag', definitions, kinds=('stats', 'arena', 'team'))
    for i in range(4):
        write(writer, 'arena', i)
        write(writer, 'team', i)
    writer.flush()
    for path in sorted((tmp_path / 'bag').glob('*.mcap')):
        with open(path, 'rb') as stream:
            reader = make_reader(stream, decoder_factories=[DecoderFactory()])
            summary = reader.get_summary()
            assert summary is not None and summary.statistics.message_count == 8
            schemas = {s.name: s for s in summary.schemas.values()}
            assert schemas['servobot_msgs/msg/ArenaState'].encoding == 'ros2msg'
            assert schemas['servobot_msgs/msg/ArenaState'].data.decode() == definitions.get(
                'servobot_msgs/msg/ArenaState').text
            arena = [d for _, c, _, d in reader.iter_decoded_messages(topics=['/arena_state'])]
    assert [a.robot_a.x for a in arena] == [make('arena', i).robot_a.x for i in range(4)]
    assert [a.robot_b.box_contact for a in arena] == [
        make('arena', i).robot_b.box_contact for i in range(4)]
    writer.close()


def test_kill_leaves_listed_files_complete_and_in_progress_work_unlisted(tmp_path,
                                                                          definitions):
    writer = new_writer(tmp_path / 'bag', definitions)
    for i in range(6):
        write(writer, 'stats', i)
        writer.flush()
    write(writer, 'stats', 6)  # queued, not flushed: what a kill -9 loses
    # what a kill -9 leaves: the directory as it is, plus a half-written file in .open/
    snapshot = tmp_path / 'killed'
    shutil.copytree(tmp_path / 'bag', snapshot)
    (snapshot / '.open' / 'killed_0-00006').mkdir()
    (snapshot / '.open' / 'killed_0-00006' / 'killed_0-00006.mcap').write_bytes(
        b'\x89MCAP0\r\n\x01garbage')
    assert same(read(snapshot)['/generation_stats'], expected('stats', range(6)))
    writer.close()


def test_kill_between_merge_and_metadata_switch_reads_each_message_once(tmp_path,
                                                                        definitions):
    writer = new_writer(tmp_path / 'bag', definitions)
    for i in range(3):
        write(writer, 'stats', i)
        writer.flush()
    # the merged file is in place, then the metadata switch fails (as if killed just then)
    real = writer._write_metadata
    calls = []

    def switch_fails():
        if len(writer._entries) and any(e.name == 'bag_0.mcap' for e in writer._entries):
            calls.append('switch')
            raise OSError('killed')
        real()

    writer._write_metadata = switch_fails
    with pytest.raises(BagError, match='killed'):
        writer.close()
    assert calls == ['switch']
    names = sorted(p.name for p in (tmp_path / 'bag').glob('*.mcap'))
    assert names == ['bag_0-00000.mcap', 'bag_0-00001.mcap', 'bag_0-00002.mcap', 'bag_0.mcap']
    assert same(read(tmp_path / 'bag')['/generation_stats'], expected('stats', range(3)))


def test_bad_arguments_are_refused(tmp_path, definitions):
    (tmp_path / 'exists').mkdir()
    with pytest.raises(BagError, match='exists already'):
        BagWriter(tmp_path / 'exists')
    with pytest.raises(BagError, match='flush interval must be > 0'):
        BagWriter(tmp_path / 'a', flush_interval=0)
    with pytest.raises(BagError, match='segment length must be >= 0'):
        BagWriter(tmp_path / 'b', segment_seconds=-1)
    writer = new_writer(tmp_path / 'c', definitions)
    with pytest.raises(BagError, match='was not added'):
        writer.write('/nope', 1, b'')
    with pytest.raises(BagError, match='recorded already'):
        writer.add_topic(Topic('/generation_stats', definitions.get(
            'servobot_msgs/msg/GenerationStats')))
    writer.close()
