#!/usr/bin/env bash
# bench/loop_throughput: env-steps/s of the lock-step loop (sim + features + three pose policies +
# composer) with 8 and 64 envs, as separate processes (pipeline.launch) and as nodelets in one
# manager (pipeline.launch manager:=humanoid_manager), each next to raw EnvBatch stepping measured in the same run;
# then 64 envs with the pose policies inside composer_node (pose_in_composer:=true);
# then 64 envs as two independent lock-step groups of 32 (compose_groups.launch: one group's physics
# runs while the other's state is in features, policies and composer); then the paper-size MLP's
# inference cost (bench/mlp_inference).
# Usage: bench/loop_throughput.sh [STEPS]   (run from the repository root after `make build`)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
source scripts/ros_env.sh
STEPS=${1:-1500}
OUT=$(mktemp -d)
raw() {  # raw EnvBatch env-steps/s for N envs on 2 threads (the sim_throughput binary's ODE path)
  "$BUILD/bench/sim_throughput" --seconds 2 --rounds 1 --envs "$1" --raw-only 2>/dev/null | awk -F'|' '/ODE  N envs, 2 threads/ {gsub(/ /,"",$3); print $3}'
}
run_until() {  # LOG FILE... -- ROSLAUNCH ARGS: run roslaunch until every FILE exists (sim_node summaries), then stop it
  local log=$1 files=() pid
  shift
  while [ "$1" != "--" ]; do files+=("$1"); shift; done
  shift
  timeout 300 roslaunch humanoid_skills "$@" >"$log" 2>&1 &
  pid=$!
  for _ in $(seq 1 600); do
    local missing=0
    for f in "${files[@]}"; do [ -f "$f" ] || missing=1; done
    [ "$missing" = 0 ] && break
    sleep 0.5
  done
  kill -INT "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
}
loop() {  # processes|nodelets, envs [extra roslaunch args] -> env-steps/s of pipeline.launch (sim_node's summary, start-up excluded)
  local form=$1 n=$2
  shift 2
  local csv="$OUT/${form}_${n}${1:+_hosted}.csv"
  local manager=""
  [ "$form" = nodelets ] && manager=humanoid_manager
  run_until "${csv%.csv}.log" "$csv" -- pipeline.launch manager:="$manager" num_envs:="$n" max_steps:="$STEPS" summary_csv:="$csv" "$@"
  tail -n 1 "$csv" | cut -d, -f3
}
echo "loop_throughput: lock-step loop vs raw EnvBatch (2 threads), $STEPS steps per case; raw is measured"
echo "right before and right after each loop case and the ratio uses the mean of the two readings"
echo
echo "| envs | raw EnvBatch before / between / after | processes | ratio | nodelets | ratio |"
echo "|---:|---:|---:|---:|---:|---:|"
for n in 8 64; do
  r0=$(raw "$n")
  p=$(loop processes "$n")
  r1=$(raw "$n")
  q=$(loop nodelets "$n")
  r2=$(raw "$n")
  awk -v n="$n" -v r0="$r0" -v r1="$r1" -v r2="$r2" -v p="$p" -v q="$q" 'BEGIN { printf "| %d | %.0f / %.0f / %.0f | %.0f | %.2f | %.0f | %.2f |\n", n, r0, r1, r2, p, 2 * p / (r0 + r1), q, 2 * q / (r1 + r2) }'
done
# The same 64 envs with the pose policies run inside composer_node (hosted_policies, the way
# ros_control's controllers run inside controller_manager): 4 messages per step instead of 10.
r0=$(raw 64)
p=$(loop processes 64 pose_in_composer:=true)
r1=$(raw 64)
q=$(loop nodelets 64 pose_in_composer:=true)
r2=$(raw 64)
awk -v r0="$r0" -v r1="$r1" -v r2="$r2" -v p="$p" -v q="$q" 'BEGIN { printf "| 64, pose policies in the composer | %.0f / %.0f / %.0f | %.0f | %.2f | %.0f | %.2f |\n", r0, r1, r2, p, 2 * p / (r0 + r1), q, 2 * q / (r1 + r2) }'
groups() {  # nodelets (true/false) [extra roslaunch args] -> env-steps/s of 2 x 32 envs: all env-steps over the longer wall time
  local nl=$1
  shift
  local pre="$OUT/groups_${nl}${1:+_hosted}_"
  run_until "${pre%_}.log" "${pre}group0.csv" "${pre}group1.csv" -- compose_groups.launch num_envs:=32 \
    manager:="$([ "$nl" = true ] && echo humanoid_manager)" max_steps:="$STEPS" summary_prefix:="$pre" "$@"
  tail -q -n 1 "${pre}group0.csv" "${pre}group1.csv" | awk -F, '{ steps += $1 * 32; if ($2 > wall) wall = $2 } END { print steps / wall }'
}
groups_row() {  # label [extra roslaunch args]
  local label=$1
  shift
  local r0 r1 r2 p q
  r0=$(raw 64)
  p=$(groups false "$@")
  r1=$(raw 64)
  q=$(groups true "$@")
  r2=$(raw 64)
  awk -v l="$label" -v r0="$r0" -v r1="$r1" -v r2="$r2" -v p="$p" -v q="$q" 'BEGIN { printf "| %s | %.0f / %.0f / %.0f | %.0f | %.2f | %.0f | %.2f |\n", l, r0, r1, r2, p, 2 * p / (r0 + r1), q, 2 * q / (r1 + r2) }'
}
groups_row "64 as 2 x 32 groups"
groups_row "64 as 2 x 32 groups, pose policies in the composers" pose_in_composer:=true
echo
echo "sim_node's wall time over the whole run (its summary's last row): waiting for the command /"
echo "stepping the batch / publishing the state"
echo
echo "| case | wait | step | publish |"
echo "|---|---:|---:|---:|"
for f in "$OUT"/*.csv; do
  tail -n 1 "$f" | awk -F, -v c="$(basename "$f" .csv)" 'NF >= 12 { printf "| %s | %.2f | %.2f | %.2f |\n", c, $10, $11, $12 }'
done
echo
echo "targets (64 envs): processes >= 0.60 of raw, nodelets >= 0.80 of raw"
echo
if [ -x "$BUILD/bench/mlp_inference" ]; then "$BUILD/bench/mlp_inference"; fi
rm -rf "$OUT"
