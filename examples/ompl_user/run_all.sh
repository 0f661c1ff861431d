#!/bin/sh
# Runs the ompl_user programs built in BINDIR (default: the current directory) and exits non-zero
# if any of them fails (every program still runs). Environment: OMPL_USER_CHAIN_ARGS, the
# kinematic_chain arguments (default "3 10 1": runs, time limit in s for 3/5 links, for 7/10 links;
# at 1 s OSP and PDFS solve 7 and 10 links, in 0.05-0.4 s (docs/PERFORMANCE.md has the 60 s runs):
# what this run checks is that every claim stays valid; the test suite's downstream_ompl_user passes
# "2 10 0.1" (tests/CMakeLists.txt), where some of OSP's and PDFS's runs time out);
# OMPL_USER_WORKDIR, where point2d_maze writes its PPM (default: a temporary directory).
#   examples/ompl_user/run_all.sh build-ompl-user
set -u
BINDIR=${1:-.}
status=0
if [ -n "${OMPL_USER_WORKDIR:-}" ]; then
  WORK=$OMPL_USER_WORKDIR
  mkdir -p "$WORK"
else
  WORK=$(mktemp -d)
  trap 'rm -rf "$WORK"' EXIT
fi
run() {
  name=$1
  shift
  if [ ! -x "$BINDIR/$name" ]; then
    echo "=== $name: MISSING ($BINDIR/$name)"
    status=1
    return
  fi
  echo "=== $name $*"
  "$BINDIR/$name" "$@"
  rc=$?
  if [ $rc -eq 0 ]; then
    echo "=== $name: ok"
  else
    echo "=== $name: FAILED (exit $rc)"
    status=1
  fi
  echo
}
run spaces_check
# shellcheck disable=SC2086
run kinematic_chain ${OMPL_USER_CHAIN_ARGS:-3 10 1}
run point2d_maze - 4 "$WORK/maze.ppm"
if [ $status -eq 0 ]; then echo "run_all: all programs passed"; else echo "run_all: FAILED"; fi
exit $status
