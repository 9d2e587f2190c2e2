"""The sim node's messages (servobot_sim.sim_markers) from model snapshots: message classes as
data, plain pytest, no ROS graph. The process test (test_sim_node.py) sees them published."""
from builtin_interfaces.msg import Time
import pytest
from visualization_msgs.msg import Marker

from servobot_sim import arena_config, model, sim_markers

M = 0.01   # metres per arena unit
STAMP = Time(sec=12, nanosec=5)


@pytest.fixture
def solo_b():
    arena = model.ArenaModel(stage=arena_config.STAGE_APPROACH, present=('b',))
    return arena, arena.snapshot()


def test_the_arena_state_is_in_units_with_the_robots_ids(solo_b):
    arena, snapshot = solo_b
    msg = sim_markers.arena_state(snapshot, STAMP)
    assert msg.header.frame_id == 'arena' and msg.header.stamp == STAMP
    assert (msg.step, msg.stage, msg.finished) == (0, 1, False)
    assert (msg.box_x, msg.box_y) == arena.config.box_start
    assert (msg.robot_a.robot, msg.robot_b.robot) == (0, 1)
    assert not msg.robot_a.present and msg.robot_b.present
    assert (msg.robot_b.x, msg.robot_b.y) == arena.config.start_b[:2]
    assert msg.robot_b.header.stamp == STAMP


def test_poses_in_metres_for_the_present_robots_and_the_box(solo_b):
    arena, snapshot = solo_b
    poses = sim_markers.poses(snapshot, STAMP)
    assert list(poses) == ['b', 'box']
    x, y, _ = arena.config.start_b
    assert (poses['b'].pose.position.x, poses['b'].pose.position.y) == (x * M, y * M)
    assert all(p.header.frame_id == 'arena' and p.header.stamp == STAMP for p in poses.values())


def test_markers_delete_an_absent_robot_and_draw_a_path_of_one_point(solo_b):
    arena, snapshot = solo_b
    markers = {m.ns: m for m in sim_markers.markers(snapshot, arena.config,
                                                    [arena.config.box_start], STAMP).markers}
    assert markers['robot_a'].action == markers['robot_a_heading'].action == Marker.DELETE
    assert markers['robot_b'].action == Marker.ADD
    assert len(markers['box_path'].points) == 2   # a LINE_STRIP needs two points
    size = arena.config.arena_size * M
    assert (size, size) in [(p.x, p.y) for p in markers['arena'].points]
    for m in markers.values():
        assert m.header.frame_id == 'arena' and m.header.stamp == STAMP
        assert all(-0.1 <= v <= size + 0.1 for p in m.points for v in (p.x, p.y, p.z))
