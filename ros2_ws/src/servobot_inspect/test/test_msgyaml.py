"""Messages as YAML, the way `ros2 topic echo` prints them."""
import math

from geometry_msgs.msg import PoseWithCovariance
from rclpy.serialization import serialize_message
from rosbags.typesys import Stores, get_typestore
from std_msgs.msg import ByteMultiArray, UInt8MultiArray
import yaml

from servobot_inspect.msgdefs import DefinitionStore, parse_definition
from servobot_inspect.msgyaml import to_plain, to_yaml
from servobot_msgs.msg import Chromosome, Gene, Team


def test_chromosome_prints_in_field_order_with_nan():
    msg = Chromosome(robot=1, id=7, approach_cycle=[Gene(turn=16, repetitions=3)],
                     fitness=float('nan'))
    assert to_yaml(msg) == (
        'robot: 1\n'
        'id: 7\n'
        'approach_cycle:\n'
        '- turn: 16\n'
        '  repetitions: 3\n'
        '  speed: 0\n'
        'push_cycle: []\n'
        'fitness: .nan\n'
        "layout: ''\n"
        'regain_cycle: []\n')


def test_nested_message_strings_and_floats():
    msg = Team(fitness=15625.0, stage=2, generation=5000, partner_scheme='pal')
    doc = yaml.safe_load(to_yaml(msg))
    assert list(doc) == ['robot_a', 'robot_b', 'fitness', 'stage', 'generation',
                         'partner_scheme']
    assert doc['fitness'] == 15625.0 and isinstance(doc['fitness'], float)
    assert doc['partner_scheme'] == 'pal'
    assert doc['robot_b'] == {'robot': 0, 'id': 0, 'approach_cycle': [], 'push_cycle': [],
                              'fitness': 0.0, 'layout': '', 'regain_cycle': []}


def test_arrays_numpy_and_bytes_become_plain_lists():
    pose = PoseWithCovariance()
    pose.covariance[0] = 0.5
    pose.covariance[35] = -2.0
    plain = to_plain(pose)
    assert plain['covariance'][0] == 0.5 and plain['covariance'][35] == -2.0
    assert len(plain['covariance']) == 36 and all(type(v) is float for v in plain['covariance'])
    data = ByteMultiArray(data=[b'\x01', b'\xff'])
    assert to_plain(data)['data'] == [1, 255]
    data = UInt8MultiArray(data=[0, 7, 255])
    assert to_plain(data)['data'] == [0, 7, 255]
    assert 'data:\n- 0\n- 7\n- 255\n' in to_yaml(data)


def test_rclpy_message_and_rosbags_message_print_the_same():
    # echo prints rclpy messages; bag tools deserialize with rosbags: same YAML for both
    msg = Team(fitness=14200.5, stage=2, generation=42, partner_scheme='cca')
    msg.robot_a.approach_cycle = [Gene(turn=k, repetitions=31 - k) for k in range(9)]
    msg.robot_b.fitness = math.inf
    definition = DefinitionStore().get('servobot_msgs/msg/Team')
    store = get_typestore(Stores.EMPTY)
    store.register(parse_definition(definition.msgtype, definition.encoding, definition.text))
    decoded = store.deserialize_cdr(bytes(serialize_message(msg)), 'servobot_msgs/msg/Team')
    assert to_yaml(decoded) == to_yaml(msg)
    pose = PoseWithCovariance()
    pose.covariance[3] = 1.5
    decoded = get_typestore(Stores.ROS2_KILTED).deserialize_cdr(
        bytes(serialize_message(pose)), 'geometry_msgs/msg/PoseWithCovariance')
    assert to_yaml(decoded) == to_yaml(pose)
