#!/usr/bin/env bash
# Builds and runs every test (gtest and rostest) and fails when any test fails.
# `catkin_make run_tests` exits 0 on failures, so the gate is catkin_test_results.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
JOBS=${JOBS:-2}
source scripts/ros_env.sh
rm -rf "$BUILD/test_results"
cmake --build "$BUILD" --target tests -j"$JOBS" -- --no-print-directory
# run_tests itself may stop at the first failing target; keep going to report them all.
cmake --build "$BUILD" --target run_tests -j1 -- -k --no-print-directory || true
# The Python helpers (src/humanoid_skills): pytest, its results beside the others.
/usr/bin/python3 -m pytest -q test/python --junitxml="$BUILD/test_results/humanoid_skills/pytest-python.xml" || true
echo "== test results =="
catkin_test_results --verbose "$BUILD/test_results" | tail -n 40
unit_rc=0
catkin_test_results "$BUILD/test_results" >/dev/null || unit_rc=$?
# The package in a fresh catkin workspace: catkin_make, catkin_make install, and the main job's
# pipeline and one rostest from the install space (a second full build: about 10 minutes here).
ws_rc=0
if [ "${SKIP_CATKIN_WORKSPACE:-0}" != 1 ]; then
  echo "== catkin workspace =="
  JOBS="$JOBS" bash scripts/test_catkin_workspace.sh || ws_rc=$?
fi
[ "$unit_rc" -eq 0 ] && [ "$ws_rc" -eq 0 ]
