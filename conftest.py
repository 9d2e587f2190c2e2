"""The suite's shared fixtures: one testing package (testing/servobot_testing, on pytest's
pythonpath), loaded here for every test directory."""
pytest_plugins = ['servobot_testing.processes']
