"""team_goal: one RunTeam goal from a team file, its feedback and its result. A thin rclpy
layer over team_goal.py.

    ros2 run servobot_bridge team_goal TEAM.yaml    ./run servobot_bridge team_goal TEAM.yaml
"""
import os
import sys
import time

from rclpy.action import ActionClient

from servobot_msgs.action import RunTeam
from servobot_sim import ros_layer, team_io

from . import team_goal


def send(node, executor, args, team):
    client = ActionClient(node, RunTeam, args.action,   # the server's depth: no cycle lost
                          feedback_sub_qos_profile=ros_layer.RUN_TEAM_FEEDBACK)
    if not client.wait_for_server(timeout_sec=args.timeout):
        print(f'team_goal: no RunTeam server on {node.resolve_topic_name(args.action)} within '
              f'{args.timeout:g} s (ROS_DOMAIN_ID {os.environ.get("ROS_DOMAIN_ID", "0")})',
              file=sys.stderr)
        return team_goal.EXIT_FAILED
    goal = RunTeam.Goal(team=team_io.team_to_msg(team), max_steps=args.max_steps,
                        from_start_poses=not args.where_they_stand)
    sent = client.send_goal_async(
        goal, feedback_callback=lambda m: print(team_goal.feedback_line(m.feedback), flush=True))
    executor.spin_until_future_complete(sent)
    handle = sent.result()
    if not handle.accepted:
        print('team_goal: the goal was not accepted', file=sys.stderr)
        return team_goal.EXIT_FAILED
    done = handle.get_result_async()
    try:
        executor.spin_until_future_complete(done)
    except KeyboardInterrupt:   # cancel it: the robots stand at once
        handle.cancel_goal_async()
        deadline = time.monotonic() + 5.0
        while not done.done() and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.1)
        if not done.done():
            print('team_goal: cancelled; no result yet', file=sys.stderr)
            return 130
    lines, code = team_goal.result_lines(done.result().result)
    for line in lines:
        print(line, flush=True)
    return code


def main(args=None):
    argv, own = ros_layer.ros_argv(args)
    options = team_goal.build_parser().parse_args(own)
    try:
        team = team_goal.check(options)
    except ValueError as exc:
        print(f'team_goal: {exc}', file=sys.stderr)
        return team_goal.EXIT_USAGE
    return ros_layer.run_client('team_goal', lambda node, executor: send(node, executor,
                                                                         options, team), argv)


if __name__ == '__main__':
    sys.exit(main())
