#!/usr/bin/env bash
# The package as a catkin citizen: copies the committed tree (git ls-files) into a fresh catkin
# workspace, builds it with catkin_make and installs it with catkin_make install, then from the
# install space alone runs the main job's pipeline (a few steps of demo.launch with the trained
# models of models/) and one rostest (install_smoke.test). Exits non-zero on any failure.
# usage: bash scripts/test_catkin_workspace.sh [WORKSPACE]   (default: a new temporary directory)
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
made_ws=0
if [ -n "${1:-}" ]; then WS=$1; else WS=$(mktemp -d /tmp/hs_catkin_ws.XXXXXX); made_ws=1; fi
JOBS=${JOBS:-2}
mkdir -p "$WS/src/humanoid_skills"
log() { echo "test_catkin_workspace: $*"; }
log "workspace $WS"
if git -C "$ROOT" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  (cd "$ROOT" && git ls-files -z --cached --others --exclude-standard | xargs -0 tar -cf -) | tar -xf - -C "$WS/src/humanoid_skills"
else
  tar -C "$ROOT" --exclude=./build --exclude=./output -cf - . | tar -xf - -C "$WS/src/humanoid_skills"
fi
cd "$WS"
# A quiet build: progress lines, not make's directory chatter.
export MAKEFLAGS="${MAKEFLAGS:-} --no-print-directory"
quiet() { grep -E --line-buffered '^\[ *[0-9]+%\]|error|Error|warning: unused' || true; }
log "catkin_make (build)"
set +e
catkin_make -DCMAKE_BUILD_TYPE=Release -DCATKIN_ENABLE_TESTING=OFF -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3 -j"$JOBS" 2>&1 | tee "$WS/build.log" | quiet | awk 'NR % 25 == 1 || /rror/ { print; fflush() }'
rc=${PIPESTATUS[0]}
set -e
[ "$rc" -eq 0 ] || { log "catkin_make FAILED ($rc)"; tail -n 40 "$WS/build.log"; exit 1; }
log "catkin_make install"
set +e
catkin_make install -DCATKIN_ENABLE_TESTING=OFF -j"$JOBS" >"$WS/install.log" 2>&1
rc=$?
set -e
[ "$rc" -eq 0 ] || { log "catkin_make install FAILED ($rc)"; tail -n 30 "$WS/install.log"; exit 1; }
for f in lib/libhs_learning.so lib/humanoid_skills/render_node lib/humanoid_skills/trainer_node \
         share/humanoid_skills/models/grasp_hand_quick.pt share/humanoid_skills/scripts/report \
         share/humanoid_skills/launch/pipeline.launch include/humanoid_skills/sim/env_batch.h; do
  [ -e "install/$f" ] || { log "install/$f is missing"; exit 1; }
done
# From here on only the install space: a new shell environment without the source tree's devel.
export ROS_HOSTNAME=localhost ROS_HOME="$WS/ros_home"
mkdir -p "$ROS_HOME"
set +u
# shellcheck disable=SC1091
source "$WS/install/setup.bash"
set -u
share=$(rospack find humanoid_skills)
[ "$share" = "$WS/install/share/humanoid_skills" ] || { log "rospack finds $share, not the install space"; exit 1; }
port=$(( 20000 + RANDOM % 20000 ))
export ROS_MASTER_URI=http://localhost:$port
log "demo.launch (trained models, 2 envs, 40 steps) from $share"
out="$WS/demo"
mkdir -p "$out"
set +e
timeout 240 roslaunch -p "$port" humanoid_skills demo.launch output_dir:="$out" trained:=true num_envs:=2 max_steps:=40 \
  record_steps:=10 >"$WS/demo.log" 2>&1
set -e
rows=$(grep -c '^[0-9]' "$out/summary.csv" 2>/dev/null || true)
if [ "${rows:-0}" -lt 1 ] || ! grep -q "sim_node: done" "$WS/demo.log" || ! grep -q "checkpoint loaded" "$WS/demo.log"; then
  log "demo.launch from the install space FAILED"; tail -n 40 "$WS/demo.log"; exit 1
fi
log "demo: $(grep -o 'sim_node: done.*' "$WS/demo.log" | sed 's/\x1b\[[0-9;]*m//g' | head -n 1)"
log "rostest install_smoke.test"
# rostest's hztest starts with `env python3`: Debian's, which has rospy, must come first on PATH.
PATH="/usr/bin:$PATH" timeout 200 rostest "$share/test/install_smoke.test" >"$WS/rostest.log" 2>&1 || { log "rostest FAILED"; tail -n 40 "$WS/rostest.log"; exit 1; }
grep -q "RESULT: SUCCESS" "$WS/rostest.log" || { log "rostest did not succeed"; tail -n 40 "$WS/rostest.log"; exit 1; }
log "OK: built, installed, demo and rostest ran from the install space"
# A workspace this script made is removed after success (KEEP_WORKSPACE=1 keeps it); a failed one stays for a look.
if [ "$made_ws" = 1 ] && [ "${KEEP_WORKSPACE:-0}" != 1 ]; then rm -rf "$WS"; fi
