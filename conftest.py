"""The suite's shared fixtures: one testing package (testing/servobot_testing, on pytest's
pythonpath), loaded here for every test directory: `processes` and `module_processes` (the
lab's and bridges' programs), `stamp` and `module_stamp` (emulated Stamps, each a process),
and each test's own ROS_DOMAIN_ID (`ros_domain`; `module_domain` for a module's shared graph)."""
import signal

pytest_plugins = ['servobot_testing.domains', 'servobot_testing.processes',
                  'servobot_testing.stamp']

# A suite started in the background by a shell without job control (`(make test &)`, nohup
# from a script) inherits an ignored SIGINT, and so would every process it starts: the tests
# that press Ctrl-C on their programs need it. A handler here (not SIG_IGN) is reset to the
# default in each child at exec, so the children see Ctrl-C as a user's shell delivers it.
if signal.getsignal(signal.SIGINT) == signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)
