"""A rosbag2 bag in MCAP storage that a kill -9 cannot make unreadable.

rosbags' MCAP writer keeps its chunk in memory until 1 MiB and writes the summary and footer
only on close, and every reader (rosbags, rosbag2's MCAP plugin, Foxglove) wants a footer, so a
killed writer would lose everything. Instead the bag is a rosbag2 split bag whose files are each
closed cleanly:

- Messages are collected in memory and, every `flush_interval` seconds, written as one complete
  MCAP file (`<bag>_<k>-<nnnnn>.mcap`), built in `.open/` and renamed into the bag. Then
  metadata.yaml, which lists only closed files, is replaced atomically. A kill therefore loses
  only the messages received since the last flush.
- Every `segment_seconds`, and on close, a background thread merges the current segment's
  files into one `<bag>_<k>.mcap`: written aside, renamed in, metadata.yaml switched to it, and
  only then the small files removed. At every instant metadata.yaml names complete files that
  hold each message exactly once.

Each file embeds the complete message definitions of its topics (see msgdefs), and
metadata.yaml is rosbag2's version 9 format, so `ros2 bag info/play`, Foxglove and rosbags read
the bag. No rclpy here.
"""
import contextlib
import os
import pathlib
import queue
import threading
import time

from rosbags.rosbag2 import Reader, StoragePlugin, Writer
from rosbags.rosbag2.metadata import dump_qos_v9
import yaml

from servobot_inspect.errors import BagError

METADATA = 'metadata.yaml'
VERSION = 9
_DUMPER = getattr(yaml, 'CSafeDumper', yaml.SafeDumper)  # rewritten at every flush: libyaml


class Topic:
    """A recorded topic: name, complete definition (msgdefs.Definition) and offered QoS."""

    def __init__(self, name, definition, qos=()):
        self.name = name
        self.definition = definition
        self.qos = list(qos)  # rosbags.interfaces.Qos of each publisher when it was found


class FileEntry:
    """One closed MCAP file of the bag, as metadata.yaml lists it."""

    def __init__(self, name, start, end, topic_counts):
        self.name = name                  # file name inside the bag directory
        self.start = start                # earliest message, ns since the epoch
        self.end = end                    # latest message, ns since the epoch
        self.topic_counts = topic_counts  # {topic: messages in this file}

    @property
    def count(self):
        return sum(self.topic_counts.values())


def _fsync_path(path, directory=False):
    fd = os.open(path, os.O_RDONLY | (os.O_DIRECTORY if directory else 0))
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


class BagWriter:
    """Records (topic, timestamp, CDR bytes) into a crash-safe rosbag2 MCAP bag."""

    def __init__(self, path, *, flush_interval=0.5, segment_seconds=300.0, fsync=True,
                 custom_data=None, ros_distro=None, clock=time.monotonic):
        if not flush_interval > 0:
            raise BagError(f'flush interval must be > 0 s, got {flush_interval}')
        if segment_seconds is not None and not segment_seconds >= 0:
            raise BagError(f'segment length must be >= 0 s (0: one segment), got '
                           f'{segment_seconds}')
        self.path = pathlib.Path(path)
        if self.path.exists():
            raise BagError(f'{self.path} exists already: record into a new directory')
        self.name = self.path.name
        self.flush_interval = float(flush_interval)
        self.segment_seconds = float(segment_seconds or 0)
        self.fsync = fsync
        self.custom_data = {'recorder': 'servobot_inspect record'}
        self.custom_data.update(custom_data or {})
        self.ros_distro = ros_distro or os.environ.get('ROS_DISTRO') or 'kilted'
        self._clock = clock
        self._open_dir = self.path / '.open'
        try:
            self._open_dir.mkdir(parents=True)
        except OSError as err:
            raise BagError(f'cannot create {self.path}: {err.strerror}') from None

        self._lock = threading.Lock()        # topics, pending messages
        self._flush_lock = threading.Lock()  # one flush at a time
        self._meta_lock = threading.Lock()   # file entries and metadata.yaml
        self._topics = {}
        self._pending = []
        self._entries = []
        self._segment = 0
        self._segment_parts = []
        self._segment_started = None
        self.error = None  # first exception of a background thread; the bag stays readable
        self._closed = False
        self._write_metadata()

        self._stop = threading.Event()
        self._merges = queue.Queue()
        self._flusher = threading.Thread(target=self._flush_loop, name='bag-flush', daemon=True)
        self._merger = threading.Thread(target=self._merge_loop, name='bag-merge', daemon=True)
        self._flusher.start()
        self._merger.start()

    # --- recording API (thread-safe)
    def add_topic(self, topic):
        with self._lock:
            if topic.name in self._topics:
                raise BagError(f'topic {topic.name} is recorded already')
            self._topics[topic.name] = topic

    @property
    def topics(self):
        with self._lock:
            return dict(self._topics)

    def write(self, topic, timestamp, data):
        """Queue one serialized message; on disk within `flush_interval` seconds."""
        with self._lock:
            if topic not in self._topics:
                raise BagError(f'topic {topic} was not added to the bag')
            self._pending.append((topic, int(timestamp), bytes(data)))

    @property
    def files(self):
        with self._meta_lock:
            return [e.name for e in self._entries]

    @property
    def message_count(self):
        with self._meta_lock:
            return sum(e.count for e in self._entries)

    def flush(self):
        """Write the queued messages as one closed MCAP file and list it in metadata.yaml."""
        with self._flush_lock:
            with self._lock:
                batch, self._pending = self._pending, []
                topics = dict(self._topics)
            if batch:
                name = f'{self.name}_{self._segment}-{len(self._segment_parts):05d}.mcap'
                entry = self._write_file(name, [batch], topics)
                with self._meta_lock:
                    self._entries.append(entry)
                    self._write_metadata()
                if not self._segment_parts:
                    self._segment_started = self._clock()
                self._segment_parts.append(entry)
            due = (self.segment_seconds and self._segment_parts
                   and self._clock() - self._segment_started >= self.segment_seconds)
            if due:
                self._end_segment()

    def close(self):
        """Flush, merge the last segment, and wait for the merges; the bag is then final."""
        if self._closed:
            return
        self._closed = True
        self._stop.set()
        self._flusher.join()
        try:
            self.flush()
        except Exception as err:  # noqa: B902 - reported through self.error, files stay listed
            self.error = self.error or err
        with self._flush_lock:
            self._end_segment()
        self._merges.put(None)
        self._merger.join()
        with contextlib.suppress(OSError):
            self._open_dir.rmdir()
        if self.error is not None:
            raise BagError(f'recording to {self.path} failed: {self.error}') from self.error

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    # --- internals
    def _end_segment(self):
        if self._segment_parts:
            self._merges.put((self._segment, self._segment_parts))
            self._segment += 1
            self._segment_parts = []

    def _flush_loop(self):
        while not self._stop.wait(self.flush_interval):
            try:
                self.flush()
            except Exception as err:  # noqa: B902 - the recorder checks self.error
                self.error = self.error or err
                return

    def _merge_loop(self):
        while True:
            job = self._merges.get()
            if job is None:
                return
            if self.error is not None:
                continue  # keep the small files: they are listed and complete
            try:
                self._merge(*job)
            except Exception as err:  # noqa: B902 - the recorder checks self.error
                self.error = self.error or err

    def _merge(self, segment, parts):
        name = f'{self.name}_{segment}.mcap'
        merged = None
        if len(parts) == 1:
            # a second name for the same complete file: nothing to rewrite
            with contextlib.suppress(OSError):  # no hard links here: rewrite it instead
                os.link(self.path / parts[0].name, self.path / name)
                merged = FileEntry(name, parts[0].start, parts[0].end,
                                   dict(parts[0].topic_counts))
        if merged is None:
            merged = self._write_file(name, [self._read_file(p.name) for p in parts],
                                      self.topics)
        if self.fsync:
            _fsync_path(self.path, directory=True)
        with self._meta_lock:
            first = self._entries.index(parts[0])
            assert self._entries[first:first + len(parts)] == parts
            self._entries[first:first + len(parts)] = [merged]
            self._write_metadata()
        for part in parts:
            (self.path / part.name).unlink()

    def _read_file(self, name):
        with Reader(self.path / name) as reader:
            for connection, timestamp, data in reader.messages():
                yield connection.topic, timestamp, data

    def _write_file(self, name, batches, topics):
        """Write messages into `.open/`, then rename the closed file into the bag."""
        stem = name[:-len('.mcap')]
        workdir = self._open_dir / stem
        start, end, counts = None, None, {}
        with Writer(workdir, version=VERSION, storage_plugin=StoragePlugin.MCAP) as writer:
            connections = {}
            for batch in batches:
                for topic, timestamp, data in batch:
                    connection = connections.get(topic)
                    if connection is None:
                        info = topics[topic]
                        connection = connections[topic] = writer.add_connection(
                            topic, info.definition.msgtype, msgdef=info.definition.text,
                            rihs01=info.definition.rihs01, offered_qos_profiles=info.qos)
                        counts[topic] = 0
                    writer.write(connection, timestamp, data)
                    counts[topic] += 1
                    start = timestamp if start is None else min(start, timestamp)
                    end = timestamp if end is None else max(end, timestamp)
        closed = workdir / f'{stem}.mcap'
        if self.fsync:
            _fsync_path(closed)
        os.replace(closed, self.path / name)
        (workdir / METADATA).unlink()
        workdir.rmdir()
        return FileEntry(name, start or 0, end or 0, counts)

    def _write_metadata(self):
        """metadata.yaml for the closed files, replaced atomically (caller holds _meta_lock)."""
        entries = list(self._entries)
        topics = self.topics
        counts = {name: 0 for name in topics}
        for entry in entries:
            for name, count in entry.topic_counts.items():
                counts[name] = counts.get(name, 0) + count
        total = sum(counts.values())
        start = min((e.start for e in entries), default=0)
        end = max((e.end for e in entries), default=0)
        info = {
            'version': VERSION,
            'storage_identifier': 'mcap',
            'duration': {'nanoseconds': end - start},
            'starting_time': {'nanoseconds_since_epoch': start},
            'message_count': total,
            'topics_with_message_count': [
                {
                    'topic_metadata': {
                        'name': name,
                        'type': topic.definition.msgtype,
                        'serialization_format': 'cdr',
                        'offered_qos_profiles': dump_qos_v9(topic.qos),
                        'type_description_hash': topic.definition.rihs01,
                    },
                    'message_count': counts[name],
                }
                for name, topic in topics.items()
            ],
            'compression_format': '',
            'compression_mode': '',
            'relative_file_paths': [e.name for e in entries],
            'files': [
                {
                    'path': e.name,
                    'starting_time': {'nanoseconds_since_epoch': e.start},
                    'duration': {'nanoseconds': e.end - e.start},
                    'message_count': e.count,
                }
                for e in entries
            ],
            'custom_data': dict(self.custom_data),
            'ros_distro': self.ros_distro,
        }
        text = yaml.dump({'rosbag2_bagfile_information': info}, Dumper=_DUMPER,
                         sort_keys=False, default_flow_style=False)
        tmp = self.path / (METADATA + '.tmp')
        with open(tmp, 'w') as out:
            out.write(text)
            out.flush()
            if self.fsync:
                os.fsync(out.fileno())
        os.replace(tmp, self.path / METADATA)
        if self.fsync:
            _fsync_path(self.path, directory=True)
