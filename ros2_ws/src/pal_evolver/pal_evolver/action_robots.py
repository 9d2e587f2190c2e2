"""The robots of `evolve --anytime lab|robots`: a servobot_msgs/action/RunTeam server.

ActionRobots is a robots.Robots: run_team() sends the team as a RunTeam goal (virtual_lab's
lab/run_team or deploy's run_team, config.anytime_action), follows its feedback (the contact
flags of every gait cycle) and returns the result as a servobot_sim.team_trial.TeamTrial. ROS
only: the evolve node imports it, after `--no-ros` has been ruled out.
"""
import time

from rclpy.action import ActionClient

from pal_evolver import config as config_mod
from pal_evolver.robots import RobotsUnavailableError, TrialInterruptedError
from servobot_msgs.action import RunTeam
from servobot_sim import team_trial
from servobot_sim.team_io import STAGE_TEAM, TeamSpec, team_to_msg


class ActionRobots:
    """The robots of an anytime run behind a servobot_msgs/action/RunTeam server.

    run_team() is called from the run's worker thread while the main thread spins the node,
    which completes the futures. It waits at most anytime.server_timeout for the server (and
    lets it vanish no longer than that mid-trial), at most anytime.trial_timeout for a trial;
    a stop request cancels the goal. Failures raise RobotsUnavailableError (the run pauses) or
    TrialInterruptedError (stopped); nothing of a failed trial is used."""

    POLL = 0.02

    def __init__(self, node, stop_event):
        self.node = node
        self.stop_event = stop_event
        self.client = None

    def configure(self, config):
        """The action and timeouts of an anytime run's config; creates the action client."""
        self.action = config_mod.anytime_action(config)
        self.server_timeout = config['anytime.server_timeout']
        self.trial_timeout = config['anytime.trial_timeout']
        self.scheme = config['scheme']
        self.client = ActionClient(self.node, RunTeam, self.action)

    def destroy(self):
        if self.client is not None:
            self.client.destroy()
            self.client = None

    def _server_ready(self, timeout):
        deadline = time.monotonic() + timeout
        while not self.client.server_is_ready():
            if self.stop_event.is_set():
                raise TrialInterruptedError('stopped while waiting for the robots')
            if time.monotonic() > deadline:
                return False
            time.sleep(self.POLL)
        return True

    def _wait(self, future, what, timeout, handle=None):
        started, lost = time.monotonic(), None
        while not future.done():
            now = time.monotonic()
            if self.stop_event.is_set():
                self._cancel(handle)
                raise TrialInterruptedError(f'stopped during {what}')
            if not self.client.server_is_ready():
                lost = lost or now
                if now - lost > self.server_timeout:
                    self._cancel(handle)
                    raise RobotsUnavailableError(
                        f'the RunTeam server {self.action} vanished during {what} (gone for '
                        f'{self.server_timeout:g} s, anytime.server_timeout)')
            else:
                lost = None
            if now - started > timeout:
                self._cancel(handle)
                raise RobotsUnavailableError(
                    f'{what} on {self.action} took longer than {timeout:g} s '
                    '(anytime.trial_timeout): the goal was cancelled')
            time.sleep(self.POLL)
        return future.result()

    @staticmethod
    def _cancel(handle):
        if handle is not None:
            try:
                handle.cancel_goal_async()
            except Exception:  # noqa: BLE001 - the server may be gone already
                pass

    def run_team(self, genes_a, genes_b, max_steps, key):
        if not self._server_ready(self.server_timeout):
            raise RobotsUnavailableError(
                f'no RunTeam server answers on {self.action} (waited '
                f'{self.server_timeout:g} s, anytime.server_timeout): start virtual_lab '
                '(lab/run_team) or deploy (run_team)')
        goal = RunTeam.Goal()
        goal.team = team_to_msg(TeamSpec(genes_a, genes_b, STAGE_TEAM, generation=int(key[1]),
                                         partner_scheme=self.scheme))
        goal.max_steps = int(max_steps)
        goal.from_start_poses = True
        contact = {'a': [], 'b': []}

        def feedback(message):
            contact['a'].append(bool(message.feedback.contact_a))
            contact['b'].append(bool(message.feedback.contact_b))
        sent = self.client.send_goal_async(goal, feedback_callback=feedback)
        handle = self._wait(sent, 'the goal request', self.server_timeout)
        if not handle.accepted:
            raise RobotsUnavailableError(f'the RunTeam server {self.action} refused the goal')
        what = f'the robot trial (stage {key[0]}, generation {key[1]}, team {key[2]})'
        wrapped = self._wait(handle.get_result_async(), what, self.trial_timeout, handle)
        result = wrapped.result
        if not result.success:
            raise RobotsUnavailableError(
                f'{what} on {self.action} ended {result.end_reason or "without a result"}'
                f'{": " + result.message if result.message else ""}')
        try:
            return team_trial.trial_from_result(result, genes_a, genes_b, contact)
        except ValueError as exc:   # the server's fault: pause, use nothing of it
            raise RobotsUnavailableError(
                f'{what} on {self.action} returned a bad result: {exc}') from None
