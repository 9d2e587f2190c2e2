#!/usr/bin/env bash
# The entry point of tests, benchmarks and experiments (make test, bench, replicate, ...): the
# workspace's environment on loopback (tools/with_env.sh), always in a private free
# ROS_DOMAIN_ID, never an exported one, so a suite never lands on a live robots' graph.
exec "$(dirname "${BASH_SOURCE[0]}")/with_env.sh" --private-domain "$@"
