"""Two lab robots in-process, as anytime learning and its experiment drive them: each team
trial runs lab.run_team, the code the lab/run_team server runs (no action, no serial link), and
comes back as a servobot_sim.team_trial.TeamTrial. pal_evolver's Robots protocol (run_team with
genes, max_steps and a trial key) is what this class implements. No rclpy.
"""
import hashlib

from servobot_bridge import frames

from . import lab as lab_module
from . import lab_config, leg_model


def noise_seed(*parts):
    """A seed in 0..2^63-1 from integers (robot seed, stream, trial key...)."""
    digest = hashlib.sha256(repr(tuple(int(p) for p in parts)).encode()).digest()
    return int.from_bytes(digest[:8], 'little') >> 1


class LabRobots:
    """Two virtual-lab robots. seeds: the robots' deviation seeds (not 1, the robot the shipped
    table was measured on, for robots that differ from it as any two robots do). Each trial
    builds the lab afresh, its foot-slip noise seeded by (robot seed, stream, trial key): a
    trial repeats exactly on a resumed run, and two trials differ as two runs on a robot do.
    The lab's world is its own (LabConfig: config/lab_arena.yaml), whatever arena the
    simulator models.
    """

    def __init__(self, seeds=(3, 4), stream=0):
        self.seeds = {'a': int(seeds[0]), 'b': int(seeds[1])}
        for name, seed in self.seeds.items():
            leg_model.check_seed(seed, f'seeds.{name}')
        self.config = lab_config.LabConfig()
        self.model_config = leg_model.load_model_config()
        self.frames = frames.load_gait_table()
        self.stream = int(stream)
        self.trials = 0

    def lab(self, key):
        noise = {name: noise_seed(seed, self.stream, *key) for name, seed in self.seeds.items()}
        return lab_module.Lab(self.config, model_config=self.model_config,
                              gait_table=self.frames, seeds=self.seeds, noise_seeds=noise)

    def run_team(self, genes_a, genes_b, max_steps, key):
        trial = lab_module.run_team(self.lab(key), genes_a, genes_b, max_steps=max_steps)
        self.trials += 1
        trial.message = (f'in-process lab, robots seeds {self.seeds["a"]} and '
                         f'{self.seeds["b"]}: {trial.end_reason}')
        return trial
