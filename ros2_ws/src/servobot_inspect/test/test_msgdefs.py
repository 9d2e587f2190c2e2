"""Complete message definitions: rosbag2's text format, and hashes equal to rosidl's."""
import pathlib
import shutil

from mcap_ros2._dynamic import generate_dynamic
import pytest
from rclpy.serialization import serialize_message

from servobot_inspect.msgdefs import (
    SEPARATOR,
    DefinitionError,
    DefinitionStore,
    normalize_type,
    parse_definition,
)
from servobot_msgs.msg import ArenaState

SERVOBOT_TYPES = ['Gene', 'Chromosome', 'Team', 'GenerationStats', 'GaitCommand', 'RobotState',
                  'ArenaState', 'ActivationFrame']
OTHER_TYPES = ['geometry_msgs/msg/PoseStamped', 'visualization_msgs/msg/MarkerArray',
               'std_msgs/msg/ByteMultiArray', 'rcl_interfaces/msg/Log',
               'diagnostic_msgs/msg/DiagnosticArray']


@pytest.fixture(scope='module')
def store():
    return DefinitionStore()


@pytest.mark.parametrize('msgtype', [f'servobot_msgs/msg/{t}' for t in SERVOBOT_TYPES]
                         + OTHER_TYPES)
def test_hash_from_embedded_text_equals_rosidl_hash(store, msgtype):
    definition = store.get(msgtype)
    assert definition.encoding == 'ros2msg'
    installed = store.installed_hash(msgtype)
    assert installed and installed.startswith('RIHS01_')
    # a reader recomputes the hash from the embedded text alone and compares it with the bag's
    assert definition.rihs01 == installed


def test_text_is_the_msg_file_then_each_dependency_once(store):
    definition = store.get('servobot_msgs/ArenaState')
    own = store.interface_file('servobot_msgs/msg/ArenaState', 'msg').read_text()
    assert definition.text.startswith(own)  # comments and all, as rosbag2 stores it
    sections = definition.text.split(f'\n{SEPARATOR}\n')
    headers = [s.splitlines()[0] for s in sections[1:]]
    assert headers == ['MSG: std_msgs/msg/Header', 'MSG: builtin_interfaces/msg/Time',
                       'MSG: servobot_msgs/msg/RobotState']
    for section, header in zip(sections[1:], headers):
        path = store.interface_file(header[len('MSG: '):], 'msg')
        assert section == f'{header}\n{path.read_text()}'
    types = parse_definition('servobot_msgs/msg/ArenaState', 'ros2msg', definition.text)
    assert set(types) == {'servobot_msgs/msg/ArenaState', 'std_msgs/msg/Header',
                          'builtin_interfaces/msg/Time', 'servobot_msgs/msg/RobotState'}


def test_foxglove_parser_decodes_rclpy_bytes_with_the_text(store):
    definition = store.get('servobot_msgs/msg/ArenaState')
    decoders = generate_dynamic('servobot_msgs/msg/ArenaState', definition.text)
    msg = ArenaState(step=17, stage=2, box_x=130.5, box_y=127.25, finished=True, fitness=30.5)
    msg.robot_b.heading = -1.25
    msg.robot_b.endurance = 3
    msg.header.frame_id = 'arena'
    decoded = decoders['servobot_msgs/ArenaState'](serialize_message(msg))
    assert (decoded.step, decoded.stage, decoded.box_x, decoded.box_y, decoded.finished) == (
        17, 2, 130.5, 127.25, True)
    assert (decoded.robot_b.heading, decoded.robot_b.endurance) == (-1.25, 3)
    assert decoded.header.frame_id == 'arena'


def test_idl_fallback_when_no_msg_file(store, tmp_path):
    # a prefix holding only the .idl (and the rosidl .json) of Chromosome and Gene
    share = tmp_path / 'share' / 'servobot_msgs' / 'msg'
    share.mkdir(parents=True)
    for name in ('Chromosome', 'Gene'):
        for ext in ('idl', 'json'):
            shutil.copy(store.interface_file(f'servobot_msgs/msg/{name}', ext), share)
    idl_store = DefinitionStore([tmp_path])
    definition = idl_store.get('servobot_msgs/msg/Chromosome')
    assert definition.encoding == 'ros2idl'
    assert definition.text.startswith(f'{SEPARATOR}\nIDL: servobot_msgs/msg/Chromosome\n')
    assert f'\n{SEPARATOR}\nIDL: servobot_msgs/msg/Gene\n' in definition.text
    assert '#include' not in definition.text  # self-contained; rosbags cannot parse includes
    assert definition.rihs01 == store.installed_hash('servobot_msgs/msg/Chromosome')


def test_standard_types_fall_back_to_rosbags_store(store):
    bare = DefinitionStore([])
    definition = bare.get('geometry_msgs/msg/PoseStamped')
    assert definition.source == 'rosbags'
    assert definition.rihs01 == store.installed_hash('geometry_msgs/msg/PoseStamped')


def test_unknown_and_malformed_types_are_refused():
    bare = DefinitionStore([pathlib.Path('/nonexistent')])
    with pytest.raises(DefinitionError, match="no definition for 'servobot_msgs/msg/Team'"):
        bare.get('servobot_msgs/msg/Team')
    with pytest.raises(DefinitionError, match='not a ROS interface name'):
        bare.get('Team')
    assert normalize_type('std_msgs/String') == 'std_msgs/msg/String'
