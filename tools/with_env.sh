#!/usr/bin/env bash
# Run a command in the workspace's environment, isolated on this machine: DDS discovery stays on
# loopback, and the run holds a ROS_DOMAIN_ID that no other concurrent run on this machine holds.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

[ -f "$root/ros2_ws/install/setup.bash" ] || { echo "not set up yet: run 'make setup'" >&2; exit 1; }
export PATH="$root/.venv/bin:$PATH"
export VIRTUAL_ENV="$root/.venv"
export AMENT_PREFIX_PATH="$root/.venv${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}"
set +u
# shellcheck disable=SC1091
source "$root/ros2_ws/install/setup.bash"
set -u

export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
export ROS_LOG_DIR="${ROS_LOG_DIR:-${TMPDIR:-/tmp}/servobot-ros-log-$(id -u)}"
export MPLBACKEND="${MPLBACKEND:-Agg}"
export NUMBA_CACHE_DIR="${NUMBA_CACHE_DIR:-$root/.venv/.numba-cache}"

# Interactive commands (./run, make run) join a ROS_DOMAIN_ID the user exported, so that several
# shells share one graph; tests and benchmarks always take a private one.
if [ -n "${SERVOBOT_JOIN_DOMAIN:-}" ] && [ -n "${ROS_DOMAIN_ID:-}" ]; then
  export SERVOBOT_DOMAIN_HELD=1
fi
# 0..101 are the domain ids that are safe on Linux; take one by holding its lock for this run.
if [ -z "${SERVOBOT_DOMAIN_HELD:-}" ]; then
  # domain ids are machine-wide, so every user shares one sticky, world-writable lock folder
  lockdir="/tmp/servobot-domains"
  [ -d "$lockdir" ] || (umask 000 && mkdir -p -m 1777 "$lockdir")
  start=$(( ($$ + RANDOM) % 101 + 1 ))
  for i in $(seq 0 100); do
    id=$(( (start + i) % 101 + 1 ))
    [ -e "$lockdir/$id.lock" ] || (umask 000 && : >>"$lockdir/$id.lock") 2>/dev/null || true
    { exec {lockfd}<>"$lockdir/$id.lock"; } 2>/dev/null || continue  # quiet only for this
    if flock -n "$lockfd"; then
      export ROS_DOMAIN_ID=$id SERVOBOT_DOMAIN_HELD=1
      break
    fi
    exec {lockfd}>&-
  done
  [ -n "${SERVOBOT_DOMAIN_HELD:-}" ] || { echo "no free ROS_DOMAIN_ID in 1..101 on this machine" >&2; exit 1; }
  if [ -n "${SERVOBOT_JOIN_DOMAIN:-}" ]; then
    echo "servobot: ROS_DOMAIN_ID=$ROS_DOMAIN_ID on loopback (export it in another shell to join this graph)" >&2
  fi
fi
unset SERVOBOT_JOIN_DOMAIN
exec "$@"
