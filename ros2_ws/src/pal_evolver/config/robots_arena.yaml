# The arena of the robots recipe (robots.yaml): servobot_sim's paper arena, the lab's colony
# space, with execution noise 1: each gait cycle varies by the spread that the robots'
# calibration measured (distance_sd, turn_sd, lateral_sd), so evolution meets the robots'
# spread (doc/evolution.md, "Robust evaluation").
description: the paper arena with the calibrated spread as execution noise
preset: paper
execution_noise: 1.0
