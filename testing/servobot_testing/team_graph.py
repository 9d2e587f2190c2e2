"""The test's side of a team-trial graph (deploy, the bridges, the lab): a RunTeam client, a
tracker it can publish itself, /estop and deploy's stop. Its executor spins in a thread of its
own (graph.TestGraph.spin_in_background), so the tracker keeps publishing while a test waits
(test helper, not a test)."""
import math
import threading
import time

from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped
from rclpy.action import ActionClient
from rclpy.qos import QoSProfile
from std_msgs.msg import Bool
from std_srvs.srv import Trigger

from servobot_bridge.deploy_trial import STATUS_NAME
from servobot_msgs.action import RunTeam
from servobot_msgs.msg import Chromosome
from servobot_sim import ros_layer, ros_names, team_trial

from .genes import WALK, chromosome_msg, team_msg
from .graph import TestGraph
from .waiting import wait_until

TRACKER_QOS = ros_layer.TRACKER   # a camera tracker's: best effort, volatile
START_POSES = {'a': (0.10, 0.05, 0.0), 'b': (0.05, 0.10, math.pi / 2), 'box': (1.25, 1.25, 0.0)}


def goal(max_steps=3, from_start_poses=False, approach_a=WALK, approach_b=WALK,
         robot_a=Chromosome.ROBOT_A):
    """A RunTeam goal for deploy: both robots walk (approach, and push after a contact)."""
    team = team_msg(chromosome_msg(approach_a, WALK, robot=robot_a),
                    chromosome_msg(approach_b, WALK, robot=Chromosome.ROBOT_B))
    return RunTeam.Goal(team=team, max_steps=max_steps, from_start_poses=from_start_poses)


class TeamGraph(TestGraph):

    def __init__(self, name='team_test', tracker=None, tracker_rate=40.0, namespace=None):
        """tracker: a topic prefix to publish poses on (e.g. 'tracker'), or None."""
        super().__init__(name, namespace)
        self.action = ActionClient(self.node, RunTeam, ros_names.RUN_TEAM_ACTIONS['robots'],
                                   feedback_sub_qos_profile=QoSProfile(depth=1000))
        self.lab_action = ActionClient(self.node, RunTeam, ros_names.RUN_TEAM_ACTIONS['lab'],
                                       feedback_sub_qos_profile=QoSProfile(depth=1000))
        self.stop_client = self.node.create_client(Trigger, 'stop')
        self.estop = self.node.create_publisher(Bool, ros_names.ESTOP_TOPIC, 10)
        self.lock = threading.Lock()
        self.poses = dict(START_POSES)   # metres, radians; what the tracker reports
        self.muted = set()
        self.received = {}
        # (monotonic time, {key: value}) of the diagnostics of deploy in this namespace
        self.deploy_name = f'{(namespace or "").rstrip("/")}/deploy'
        self.deploy_status = []
        self.node.create_subscription(DiagnosticArray, ros_names.DIAGNOSTICS_TOPIC,
                                      self._on_diagnostics, 50)
        if tracker:
            self.pubs = {e: self.node.create_publisher(PoseStamped, f'{tracker}/{n}/pose',
                                                       TRACKER_QOS)
                         for e, n in (('a', 'robot_a'), ('b', 'robot_b'), ('box', 'box'))}
            self.node.create_timer(1.0 / tracker_rate, self._publish)
        self.spin_in_background()

    def _on_diagnostics(self, msg):
        for status in msg.status:
            if status.name == STATUS_NAME and status.hardware_id == self.deploy_name:
                with self.lock:
                    self.deploy_status.append(
                        (time.monotonic(), {kv.key: kv.value for kv in status.values}))

    def _publish(self):
        stamp = self.node.get_clock().now().to_msg()
        with self.lock:
            poses = {e: p for e, p in self.poses.items() if e not in self.muted}
        for entity, (x, y, heading) in poses.items():
            msg = team_trial.pose_msg((x * 100.0, y * 100.0, heading), stamp)
            self.pubs[entity].publish(msg)

    def subscribe(self, msg_type, topic, qos=10):
        store = []
        self.node.create_subscription(msg_type, topic, store.append, qos)
        return store

    def set_pose(self, entity, pose=None, mute=False):
        with self.lock:
            if pose is not None:
                self.poses[entity] = pose
            (self.muted.add if mute else self.muted.discard)(entity)

    @staticmethod
    def wait(predicate, timeout, what):
        """wait_until: the executor spins in its own thread meanwhile."""
        return wait_until(predicate, timeout, what)

    def wait_for_bridges(self, timeout=60.0, since=None):
        """Until deploy itself (its diagnostics after monotonic time `since`) sees both bridges'
        services and both links up: deploy refuses a goal while a bridge is not in its own
        graph, and discovery of processes started together takes seconds on a loaded host."""
        since = time.monotonic() if since is None else since

        def up():
            with self.lock:
                values = [v for t, v in self.deploy_status if t >= since][-1:]
            return bool(values) and all(
                values[0].get(f'robot_{r}_services') == 'seen'
                and values[0].get(f'robot_{r}_link_state') == 'up' for r in 'ab')
        self.wait(up, timeout, "deploy's diagnostics to show both bridges up")

    def send(self, goal_msg, feedback=None, lab=False, timeout=60.0):
        client = self.lab_action if lab else self.action
        self.wait(client.server_is_ready, timeout, f'{client._action_name} server')
        future = client.send_goal_async(
            goal_msg, feedback_callback=None if feedback is None else
            (lambda msg: feedback.append(msg.feedback)))
        self.wait(future.done, 30.0, 'the goal response')
        handle = future.result()
        assert handle.accepted   # refusals come as results with a reason
        return handle

    def result(self, handle, timeout):
        """(status, result, monotonic time the result arrived)."""
        future = handle.get_result_async()
        self.wait(future.done, timeout, 'the result')
        return future.result().status, future.result().result, time.monotonic()

    def cancel(self, handle):
        future = handle.cancel_goal_async()
        self.wait(future.done, 30.0, 'the cancel response')
        return future.result()

    def call_stop(self):
        self.wait(self.stop_client.service_is_ready, 30.0, 'deploy stop service')
        future = self.stop_client.call_async(Trigger.Request())
        self.wait(future.done, 30.0, 'stop response')
        return future.result()

