#!/usr/bin/env bash
# Builds and runs every test (gtest and rostest) and fails when any test fails.
# `catkin_make run_tests` exits 0 on failures, so the gate is catkin_test_results.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
JOBS=${JOBS:-2}
source scripts/ros_env.sh
rm -rf "$BUILD/test_results"
cmake --build "$BUILD" --target tests -j"$JOBS"
# run_tests itself may stop at the first failing target; keep going to report them all.
cmake --build "$BUILD" --target run_tests -j1 -- -k || true
echo "== test results =="
catkin_test_results --verbose "$BUILD/test_results" | tail -n 40
catkin_test_results "$BUILD/test_results" >/dev/null
