#!/usr/bin/env bash
# Run a command in the workspace's environment, on loopback only (DDS discovery never leaves the
# machine). The ROS domain, one rule for every user-facing entry point (./run, ./launch,
# make run and this script): join an exported ROS_DOMAIN_ID, or else take a free one and say
# which. Tests, benchmarks and experiments go through tools/with_test_env.sh instead, which
# always takes a private free domain (this script with --private-domain).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
private=
if [ "${1:-}" = --private-domain ]; then private=1; shift; fi
[ $# -gt 0 ] || { echo "usage: tools/with_env.sh COMMAND [ARGS...]" >&2; exit 2; }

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

# Domain ids are machine-wide, so every user shares one sticky, world-writable lock folder: a
# private domain holds its lock exclusively, a joined one shares it. So a test run never takes
# a domain that a shell has joined, and a shell that joins a test run's domain is told.
lockdir="/tmp/servobot-domains"
[ -d "$lockdir" ] || (umask 000 && mkdir -p -m 1777 "$lockdir")
open_lock() {   # open_lock ID: fd lockfd on the lock of domain ID, or fail
  [ -e "$lockdir/$1.lock" ] || (umask 000 && : >>"$lockdir/$1.lock") 2>/dev/null || true
  { exec {lockfd}<>"$lockdir/$1.lock"; } 2>/dev/null   # quiet only for this
}

exported="${ROS_DOMAIN_ID:-}"
# SERVOBOT_DOMAIN_HELD names the private domain that the run this command belongs to holds (a
# test's program joining its test's graph): not the user's export, and joined without a word.
ours=
[ -z "$exported" ] || [ "$exported" != "${SERVOBOT_DOMAIN_HELD:-}" ] || ours=1
if [ -n "$exported" ] && ! { [[ "$exported" =~ ^[0-9]{1,3}$ ]] && (( 10#$exported <= 232 )); }; then
  echo "ROS_DOMAIN_ID=$exported: must be an integer in 0..232 (1..101 are free of port clashes on Linux)" >&2
  exit 2
fi
if [ -n "$exported" ] && [ -z "$private" ]; then
  if [ -z "$ours" ] && open_lock "$exported"; then
    flock -n -s "$lockfd" || echo "servobot: ROS_DOMAIN_ID=$exported is held by a test run" \
      "on this machine; joining it all the same" >&2
  fi
else
  # 1..101 are the domain ids that are safe on Linux; take one by holding its lock for this run
  # (never the exported one, which a shell may be using without holding its lock)
  id=
  start=$(( ($$ + RANDOM) % 101 + 1 ))
  for i in $(seq 0 100); do
    candidate=$(( (start + i) % 101 + 1 ))
    [ "$candidate" != "$exported" ] || continue
    open_lock "$candidate" || continue
    # a user's command then shares its lock, so that other shells may join it
    if flock -n -x "$lockfd" && { [ -n "$private" ] || flock -n -s "$lockfd"; }; then
      id=$candidate
      break
    fi
    exec {lockfd}>&-
  done
  [ -n "$id" ] || { echo "no free ROS_DOMAIN_ID in 1..101 on this machine" >&2; exit 1; }
  export ROS_DOMAIN_ID=$id
  [ -z "$private" ] || export SERVOBOT_DOMAIN_HELD=$id
  if [ -n "$exported" ] && [ -z "$ours" ]; then
    export SERVOBOT_DOMAIN_AVOID=$exported   # the user's: a suite's tests never take it either
    echo "servobot: running in a private ROS_DOMAIN_ID=$id, not the exported $exported" \
      "(tests, benchmarks and experiments never join a graph)" >&2
  elif [ -z "$private" ]; then
    echo "servobot: ROS_DOMAIN_ID=$id on loopback (export it in another shell to join this graph)" >&2
  fi
fi
exec "$@"
