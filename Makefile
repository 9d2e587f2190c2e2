# servobot-pal: every target sets up .venv/ and the workspace first if needed (tools/setup.sh),
# then runs on loopback: `run` joins an exported ROS_DOMAIN_ID (or takes a free one and says
# which; tools/with_env.sh), the tests, benchmarks and experiments always take a private one
# (tools/with_test_env.sh), so they never land on a live graph.
SHELL := /bin/bash
ENV := tools/with_env.sh
TEST_ENV := tools/with_test_env.sh
PYTEST_ARGS ?=

.PHONY: setup run test test-distro bench replicate compare fidelity anytime model-check speed lint clean

setup:
	@tools/setup.sh

run: setup
	@$(ENV) ros2_ws/install/pal_evolver/lib/pal_evolver/evolve $(ARGS)

test: setup
	@$(TEST_ENV) python -m pytest $(PYTEST_ARGS)

# the core (non-ROS) tests with Ubuntu noble's numpy 1.26 and Python 3.12 (tools/test_distro.sh)
test-distro:
	@tools/test_distro.sh $(PYTEST_ARGS)

bench: setup
	@$(TEST_ENV) python tools/bench.py $(ARGS)

replicate: setup
	@$(TEST_ENV) ros2_ws/install/pal_evolver/lib/pal_evolver/replicate $(ARGS)

compare: setup
	@$(TEST_ENV) ros2_ws/install/pal_evolver/lib/pal_evolver/compare $(ARGS)

fidelity: setup
	@$(TEST_ENV) ros2_ws/install/pal_evolver/lib/pal_evolver/fidelity $(ARGS)

# anytime learning on lab robots against the default table and a calibration (= ./run pal_evolver anytime)
anytime: setup
	@$(TEST_ENV) ros2_ws/install/pal_evolver/lib/pal_evolver/anytime $(ARGS)

# the paper's speed variation in the simulator: replicate and compare with each chromosome layout
speed: setup
	@$(TEST_ENV) python -m pal_evolver.speed_experiment $(ARGS)

# the simulator's prediction of lab robots' paths, per gait table form (BENCH model_path_error_*)
model-check: setup
	@$(TEST_ENV) python -m pal_evolver.model_check $(ARGS)

lint: setup
	@$(TEST_ENV) ruff check .
	@$(TEST_ENV) hadolint --config docker/.hadolint.yaml docker/Dockerfile

clean:
	rm -rf ros2_ws/build ros2_ws/install ros2_ws/log .venv/.servobot/build
