"""The robots of anytime learning: one interface, whatever runs the trials.

Anytime learning (anytime.py) runs its robot tests through a `Robots`: run_team(genes_a,
genes_b, max_steps, key) runs one team trial from the start poses and returns its record, a
servobot_sim.team_trial.TeamTrial. Two implementations:

- action_robots.ActionRobots: a servobot_msgs/action/RunTeam server (virtual_lab's
  lab/run_team or deploy's run_team), the robots of `evolve --anytime lab|robots` (rclpy);
- servobot_lab.lab_robots.LabRobots: two virtual-lab robots in-process, the robots of the
  anytime experiment and the tests (no ROS).

A trial that cannot be run or used raises one of the two errors below; nothing of it is used.
No rclpy here.
"""
from typing import Protocol

from servobot_sim.team_trial import TeamTrial


class RobotsUnavailableError(RuntimeError):
    """The robots cannot run a trial now (no server, a link or the tracker lost, a refused or
    stopped trial): the run pauses, with this message, and can be resumed."""


class TrialInterruptedError(RuntimeError):
    """A stop was asked for while a robot trial ran: the trial was cancelled, not used."""


class Robots(Protocol):
    """What runs an anytime run's robot trials."""

    def run_team(self, genes_a, genes_b, max_steps: int, key: tuple) -> TeamTrial:
        """One team trial of `max_steps` gait cycles from the start poses; genes uint8
        (2, 9, 2) each; key (stage, generation, team), which names the trial (and seeds a
        simulated robot's noise). Raises RobotsUnavailableError or TrialInterruptedError."""
        ...
