"""`evolve`: one evolution run, as the evolve node (evolve_node.py) or, with --no-ros, in this
process without a ROS graph (cli.run_plain).

The flags are parsed first, so `--help` and `--no-ros` never need ROS: the ROS layer is
imported only when the run goes through it.
"""
import sys

from pal_evolver import cli


def main(argv=None):
    argv = list(sys.argv if argv is None else argv)
    try:
        # lazy: rclpy is optional here; without ROS, --help and --no-ros still work
        from rclpy.utilities import remove_ros_args
        plain = remove_ros_args(argv)
    except ImportError:
        plain = argv
    args = cli.evolve_parser().parse_args(plain[1:])
    if args.no_ros:
        return cli.run_plain(args)
    # lazy: the node and rclpy, only for a run that goes through ROS
    from pal_evolver import evolve_node
    return evolve_node.run(args, argv)


if __name__ == '__main__':
    sys.exit(main())
