"""The suite's shared fixtures: one testing package (testing/servobot_testing, on pytest's
pythonpath), loaded here for every test directory: `processes` and `module_processes` (the
lab's and bridges' programs), `stamp` and `module_stamp` (emulated Stamps, each a process)."""
pytest_plugins = ['servobot_testing.processes', 'servobot_testing.stamp']
