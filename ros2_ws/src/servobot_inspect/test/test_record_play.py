"""record, play, echo and list across processes over real DDS, with servobot_msgs types.

A test publisher process (inspect_publisher.py) publishes GenerationStats, ArenaState, a
transient-local Team and a best-effort PoseStamped, logging each message it published; the
tests rebuild those messages (inspect_samples.make) and compare them with the bag, with what
`play` delivers, and with what `echo` prints.
"""
import collections
import json
import os
import pathlib
import signal
import statistics
import subprocess
import sys
import time

import pytest
import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile
from rclpy.serialization import deserialize_message
from rosbags.highlevel import AnyReader
from rosbags.rosbag2 import Reader
import yaml

from servobot_inspect.msgyaml import to_plain
from servobot_testing.inspect_samples import (
    BEST_EFFORT,
    INSPECT,
    KINDS,
    LATCHED,
    TOPIC_KIND,
    Proc,
    make,
    same,
    workspace_free_env,
)
from servobot_testing.processes import helper_command, helper_env
from servobot_testing.waiting import wait_until

pytestmark = pytest.mark.slow
HERE = pathlib.Path(__file__).resolve().parent
PUBLISHER = helper_command('inspect_publisher')   # run with env=helper_env()
EXACT = ('stats', 'arena', 'team')  # reliable topics: every message must arrive


@pytest.fixture
def procs():
    started = []

    def start(cmd, **kwargs):
        kwargs.setdefault('env', helper_env())   # the test publisher imports servobot_testing
        started.append(Proc(cmd, **kwargs))
        return started[-1]

    yield start
    for proc in started:
        proc.stop()


def published(proc):
    """[(kind, index, monotonic time)] from the test publisher's log."""
    out = []
    for line in proc.out:
        if line.startswith('PUB '):
            _, kind, index, stamp = line.split()
            out.append((kind, int(index), float(stamp)))
    return out


def bag_counts(bag):
    """{topic: message count} as the bag's metadata.yaml has it now (closed files only)."""
    try:
        info = yaml.safe_load((bag / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    except FileNotFoundError:
        return {}
    return {t['topic_metadata']['name']: t['message_count']
            for t in info['topics_with_message_count']}


def bag_files(bag):
    """The files the bag's metadata.yaml names now."""
    try:
        info = yaml.safe_load((bag / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    except FileNotFoundError:
        return []
    return [pathlib.Path(name).name for name in info['relative_file_paths']]


def bag_messages(path):
    """{kind: [(timestamp, raw CDR)]} in bag order, with rosbags' reader."""
    out = {}
    with Reader(path) as reader:
        for connection, timestamp, raw in reader.messages():
            out.setdefault(TOPIC_KIND.get(connection.topic, connection.topic), []).append(
                (timestamp, bytes(raw)))
    return out


def decode_raw(kind, raw):
    """The bytes as a message of `kind`, in plain values (CDR padding bytes are undefined)."""
    return to_plain(deserialize_message(raw, KINDS[kind][2]))


def _key(plain):
    return json.dumps(plain, sort_keys=True)


def indices_of(kind, raws, limit):
    """Which messages of `kind` these bytes are (the samples differ for every index)."""
    known = {_key(to_plain(make(kind, i))): i for i in range(limit)}
    keys = [_key(decode_raw(kind, raw)) for raw in raws]
    missing = [k for k in keys if k not in known]
    assert not missing, f'{kind}: {len(missing)} recorded messages match no published one'
    return [known[k] for k in keys]


@pytest.fixture(scope='module')
def recorded(tmp_path_factory, module_domain):
    """A bag recorded from the test publisher, closed with Ctrl-C; and the publisher's log."""
    bag = tmp_path_factory.mktemp('record') / 'run'
    topics = [KINDS[k][0] for k in KINDS]
    recorder = Proc([str(INSPECT), 'record', '-o', str(bag), *topics, '--flush', '0.2'])
    publisher = None
    try:
        recorder.wait_for(recorder.err, 'writing', 60)
        publisher = Proc(PUBLISHER + ['--ticks', '40', '--period', '0.05',
                                      '--wait-subscribers', '--linger', '30'], env=helper_env())
        publisher.wait_for(publisher.out, 'DONE', 90)
        # the last messages cross DDS (a loaded host is slower) and are flushed: until the
        # recorder's own count in the bag's metadata.yaml (rewritten at every flush) holds
        # every reliable message the publisher logged
        sent = collections.Counter(KINDS[k][0] for k, _, _ in published(publisher))
        wait_until(lambda: all(bag_counts(bag).get(KINDS[k][0], 0) >= sent[KINDS[k][0]]
                               for k in EXACT), 60.0, 'every reliable message in the bag')
        recorder.popen.send_signal(signal.SIGINT)
        publisher.popen.send_signal(signal.SIGINT)
        assert recorder.finish(60) == 0, recorder.err
        publisher.finish(30)
        yield bag, published(publisher), recorder
    finally:
        recorder.stop()
        if publisher is not None:
            publisher.stop()


def test_bag_holds_every_published_message_field_by_field(recorded):
    bag, log, recorder = recorded
    assert any('wrote' in line for line in recorder.err), recorder.err
    # Ctrl-C closed the bag: one merged MCAP file and metadata.yaml, nothing half-written
    assert sorted(p.name for p in bag.iterdir()) == ['metadata.yaml', 'run_0.mcap']
    messages = bag_messages(bag)
    for kind in KINDS:
        sent = [i for k, i, _ in log if k == kind]
        assert sent, f'the publisher published no {kind}'
        raws = [raw for _, raw in messages.get(kind, [])]
        if kind in EXACT:
            assert len(raws) == len(sent), f'{kind}: {len(raws)} recorded, {len(sent)} sent'
            assert same([decode_raw(kind, raw) for raw in raws],
                        [to_plain(make(kind, i)) for i in sent]), f'{kind}: messages differ'
        else:  # best effort may drop, never reorder or alter
            indices = indices_of(kind, raws, len(sent))
            assert indices == sorted(indices) and len(indices) >= len(sent) // 2
    # and decoded from the embedded definitions, field by field
    with AnyReader([bag]) as reader:
        decoded = {}
        for connection, _, raw in reader.messages():
            msg = reader.deserialize(raw, connection.msgtype)
            decoded.setdefault(TOPIC_KIND[connection.topic], []).append(to_plain(msg))
    for kind in EXACT:
        sent = [i for k, i, _ in log if k == kind]
        assert same(decoded[kind], [to_plain(make(kind, i)) for i in sent]), kind


def test_metadata_records_types_hashes_and_offered_qos(recorded):
    bag, _, _ = recorded
    info = yaml.safe_load((bag / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    topics = {t['topic_metadata']['name']: t for t in info['topics_with_message_count']}
    assert set(topics) == {KINDS[k][0] for k in KINDS}
    for topic, msgtype, _, qos, _ in KINDS.values():
        meta = topics[topic]['topic_metadata']
        assert meta['type'] == msgtype
        assert meta['type_description_hash'].startswith('RIHS01_')
        offered = meta['offered_qos_profiles']
        assert len(offered) == 1
        assert offered[0]['durability'] == (
            'transient_local' if qos is LATCHED else 'volatile')
        assert offered[0]['reliability'] == ('best_effort' if qos is BEST_EFFORT else 'reliable')
    assert info['message_count'] == sum(t['message_count'] for t in topics.values())


def test_bag_decodes_where_servobot_msgs_is_not_installed(recorded):
    bag, log, _ = recorded
    env = workspace_free_env()
    proc = subprocess.run([sys.executable, str(HERE / 'inspect_isolated_reader.py'), str(bag)],
                          env=env, capture_output=True, text=True, timeout=120,
                          cwd=str(bag.parent))
    assert proc.returncode == 0, proc.stderr
    result = json.loads(proc.stdout)
    assert result['servobot_msgs_spec'] is False
    assert result['servobot_msgs_import'].startswith('ModuleNotFoundError'), result
    for reader in ('rosbags', 'mcap'):
        for kind in EXACT:
            sent = [i for k, i, _ in log if k == kind]
            want = json.loads(json.dumps([to_plain(make(kind, i)) for i in sent]))
            assert same(result[reader][KINDS[kind][0]], want), (reader, kind)


def sink(context, topics):
    """A node on `context` that keeps (topic, raw bytes, monotonic time) of what it receives."""
    node = Node('inspect_test_sink', context=context)
    got = []
    for kind in topics:
        topic, _, msg_class, qos, _ = KINDS[kind]
        # a deep reader: a stall of this process must not overwrite what play sent
        qos = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1000,
                         reliability=qos.reliability, durability=qos.durability)
        node.create_subscription(
            msg_class, topic, lambda raw, t=topic: got.append((t, bytes(raw), time.monotonic())),
            qos, raw=True)
    return node, got


@pytest.fixture
def ros_context():
    context = rclpy.Context()
    rclpy.init(context=context)
    yield context
    rclpy.try_shutdown(context=context)


@pytest.mark.parametrize('rate', [1.0, 2.0])
def test_play_republishes_the_same_sequence_with_its_timing(recorded, procs, ros_context,
                                                            rate):
    bag, _, _ = recorded
    node, got = sink(ros_context, KINDS)
    executor = SingleThreadedExecutor(context=ros_context)
    executor.add_node(node)
    try:
        # waits for this node's subscriptions: DDS discovery can take seconds on a busy machine
        player = procs([str(INSPECT), 'play', str(bag), '--delay', '0.5', '--rate', str(rate),
                        '--wait-for', *[KINDS[k][0] for k in KINDS]])
        qos_seen = []
        while player.popen.poll() is None:
            executor.spin_once(timeout_sec=0.05)
            if not qos_seen:
                qos_seen = node.get_publishers_info_by_topic('/elite_team')
        deadline = time.monotonic() + 1.0
        while time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
        assert player.finish() == 0, player.err
    finally:
        node.destroy_node()
    # the team is replayed transient-local, as it was recorded
    assert qos_seen and qos_seen[0].qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL
    recorded_messages = bag_messages(bag)
    for kind in EXACT:
        topic = KINDS[kind][0]
        received = [(raw, t) for top, raw, t in got if top == topic]
        original = recorded_messages[kind]
        sent = [raw for _, raw in original]
        if KINDS[kind][3] is LATCHED:
            # replayed with the recorded depth 1: a reader that stalls may miss one that a
            # newer replaced (KEEP_LAST 1 promises the last value), never get one out of order
            assert received and received[-1][0] == sent[-1], kind
            at = [sent.index(raw) for raw, _ in received]
            assert at == sorted(set(at)) and len(at) >= (len(sent) + 1) // 2, (kind, at)
            original = [original[i] for i in at]
        else:
            assert [raw for raw, _ in received] == sent, kind
        # timing, scaled by the rate: measured where this process received it, so a stall of
        # the receiver moves a few messages; most keep one offset from the recorded times (at
        # a wrong rate the offsets would spread over half the span)
        offsets = sorted(t - ts / 1e9 / rate for (_, t), (ts, _) in zip(received, original))
        middle = offsets[len(offsets) // 2]
        spread = sorted(abs(o - middle) for o in offsets)[len(offsets) // 2]
        span = (recorded_messages[kind][-1][0] - recorded_messages[kind][0][0]) / 1e9 / rate
        assert span > 1.5 / rate   # 1.95 s of recording, over the rate
        assert spread < 0.15 < span / 4, f'{kind}: half the messages {spread:.3f} s off'
        # the rate: from the first half's to the second half's median times (a few stalls
        # move no median), received against recorded over the rate
        half = len(received) // 2
        got_t, want_t = [t for _, t in received], [ts / 1e9 / rate for ts, _ in original]
        ratio = ((statistics.median(got_t[half:]) - statistics.median(got_t[:half]))
                 / (statistics.median(want_t[half:]) - statistics.median(want_t[:half])))
        assert abs(ratio - 1) < 0.15, f'{kind}: played at {ratio:.2f} x rate {rate}'


def test_echo_prints_each_message_as_yaml(procs):
    publisher = procs(PUBLISHER + ['--kinds', 'stats', '--period', '0.05'])
    publisher.wait_for(publisher.out, 'READY', 60)
    proc = subprocess.run([str(INSPECT), 'echo', '/generation_stats', '--count', '3',
                           '--timeout', '30'], capture_output=True, text=True, timeout=90)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.endswith('---\n')
    docs = [yaml.safe_load(d) for d in proc.stdout.split('---\n') if d.strip()]
    assert len(docs) == 3
    generations = [d['generation'] for d in docs]
    assert generations == list(range(generations[0], generations[0] + 3))
    for doc in docs:
        assert same(doc, to_plain(make('stats', doc['generation'])))
    assert proc.stdout.startswith('header:\n  stamp:\n    sec: ')


def test_echo_gets_the_latched_team_of_a_transient_local_publisher(procs):
    # one Team, published before echo starts: only transient-local delivers it
    publisher = procs(PUBLISHER + ['--kinds', 'team', '--ticks', '1', '--linger', '120'])
    publisher.wait_for(publisher.out, 'DONE', 60)
    proc = subprocess.run([str(INSPECT), 'echo', 'elite_team', '--once', '--timeout', '30'],
                          capture_output=True, text=True, timeout=90)
    assert proc.returncode == 0, proc.stderr
    docs = [yaml.safe_load(d) for d in proc.stdout.split('---\n') if d.strip()]
    assert len(docs) == 1 and same(docs[0], to_plain(make('team', 0)))


def test_list_prints_topics_with_their_types(procs):
    publisher = procs(PUBLISHER + ['--period', '0.2'])
    publisher.wait_for(publisher.out, 'READY', 60)
    wanted = [f'{topic} [{msgtype}]' for topic, msgtype, *_ in KINDS.values()]
    deadline = time.monotonic() + 60
    while True:  # discovery time varies with the machine's load: ask again until it is done
        proc = subprocess.run([str(INSPECT), 'list', '--wait', '2'], capture_output=True,
                              text=True, timeout=90)
        assert proc.returncode == 0, proc.stderr
        lines = proc.stdout.splitlines()
        if all(line in lines for line in wanted) or time.monotonic() > deadline:
            break
    for line in wanted:
        assert line in lines, proc.stdout
    assert lines == sorted(lines)


def test_kill_9_keeps_every_message_older_than_one_second(procs, tmp_path):
    bag = tmp_path / 'killed'
    publisher = procs(PUBLISHER + ['--period', '0.02'])
    publisher.wait_for(publisher.out, 'READY', 60)
    # short segments, so merges run while recording and the kill may land in one
    recorder = procs([str(INSPECT), 'record', '-o', str(bag), '--all', '--segment', '1',
                      '--exclude', '^/(rosout|parameter_events)$'])
    for kind in KINDS:
        recorder.wait_for(recorder.err, f'recording {KINDS[kind][0]} ', 60)
    # the kill lands while it records, after a merge of its 1 s segments has run and with
    # enough on disk: the bag's metadata names a merged segment (<bag>_<k>.mcap) and more
    # than 100 ArenaStates (2 s of them)
    wait_until(lambda: any('-' not in name for name in bag_files(bag))
               and bag_counts(bag).get('/arena_state', 0) > 100, 60.0,
               'a merged segment and 2 s of messages in the bag')
    killed_at = time.monotonic()
    os.kill(recorder.popen.pid, signal.SIGKILL)
    recorder.finish(30)
    # the publisher's log up to the kill: until it logged a message published after it
    wait_until(lambda: any(t > killed_at for _, _, t in published(publisher)), 30.0,
               "the publisher's log past the kill")
    log = published(publisher)
    messages = bag_messages(bag)  # readable: metadata.yaml names only complete files
    losses = []
    for kind in KINDS:
        indices = indices_of(kind, [raw for _, raw in messages[kind]], len(log))
        assert indices == sorted(indices) and len(set(indices)) == len(indices), kind
        sent = {i: t for k, i, t in log if k == kind}
        if kind in EXACT:
            old_enough = [i for i, t in sent.items() if indices[0] <= i and
                          t <= killed_at - 1.0]
            missing = sorted(set(old_enough) - set(indices))
            assert not missing, f'{kind}: lost {missing} (published > 1 s before the kill)'
            assert len(old_enough) >= (5 if kind == 'team' else 50)
            losses.append(killed_at - sent[indices[-1]])
    print(f'kill -9: newest message on disk was published {min(losses):.3f} s before the kill')
    with AnyReader([bag]) as reader:
        assert reader.message_count == sum(len(v) for v in messages.values())
        for connection, _, raw in reader.messages():
            if connection.topic == '/arena_state':
                msg = reader.deserialize(raw, connection.msgtype)
                i = msg.header.stamp.sec - make('arena', 0).header.stamp.sec
                assert same(to_plain(msg), to_plain(make('arena', i)))


OLD_BAG = HERE / 'data' / 'bag_before_speed'   # recorded before Gene.speed and its kin existed


def test_a_bag_from_before_the_speed_fields_plays_as_the_installed_types(procs, ros_context):
    """The bag's Team and ArenaState were recorded by older definitions: play reads them by
    the definitions stored in the bag and publishes the installed types, every shared field
    as recorded and the new ones (Gene.speed, Chromosome.layout and regain_cycle,
    RobotState.speed) at their defaults; a topic whose type did not change goes out byte for
    byte."""
    node, got = sink(ros_context, KINDS)
    executor = SingleThreadedExecutor(context=ros_context)
    executor.add_node(node)
    try:
        player = procs([str(INSPECT), 'play', str(OLD_BAG), '--delay', '0.5',
                        '--wait-for', *[KINDS[k][0] for k in KINDS]])
        while player.popen.poll() is None:
            executor.spin_once(timeout_sec=0.05)
        wait_until(lambda: executor.spin_once(timeout_sec=0.05) or
                   sum(t == '/arena_state' for t, _, _ in got) >= 10, 30.0,
                   "the bag's 10 arena states")
        assert player.finish() == 0, player.err
    finally:
        node.destroy_node()
    err = '\n'.join(player.err)
    assert 'recorded as an older servobot_msgs/msg/Team' in err
    assert 'older geometry_msgs' not in err
    teams = [decode_raw('team', raw) for t, raw, _ in got if t == '/elite_team']
    assert teams
    for team in teams:
        assert any(_same_but_new(to_plain(make('team', i)), team) for i in range(40))
    for robot in ('robot_a', 'robot_b'):
        assert teams[-1][robot]['layout'] == '' and teams[-1][robot]['regain_cycle'] == []
        assert all(g['speed'] == 0 for g in teams[-1][robot]['approach_cycle'])
    states = [decode_raw('arena', raw) for t, raw, _ in got if t == '/arena_state']
    assert [s['robot_a']['speed'] for s in states] == [0] * len(states)
    for s in states:
        assert any(_same_but_new(to_plain(make('arena', i)), s) for i in range(40))
    poses = [raw for t, raw, _ in got if t == '/robot_a/pose']
    stored = [raw for _, raw in bag_messages(OLD_BAG)['pose']]
    assert set(poses) <= set(stored) and poses


NEW_FIELDS = {'speed', 'layout', 'regain_cycle'}


def _same_but_new(made, played):
    """`played` equals `made` on every field but the new ones (which `made` has set too)."""
    if isinstance(made, dict):
        return all(k in NEW_FIELDS or _same_but_new(v, played[k]) for k, v in made.items())
    if isinstance(made, list):
        return len(made) == len(played) and all(map(_same_but_new, made, played))
    return made == played or (made != made and played != played)   # NaN == NaN
