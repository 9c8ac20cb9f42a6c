#!/usr/bin/env bash
# bench/loop_cpu: where the CPU of the lock-step loop goes. Runs pipeline.launch (one process per
# node; LAUNCH below picks another) with N envs, reads every node's CPU time (/proc/PID/stat, user + system) at sim_node's
# first progress row and again WINDOWS progress rows later, and prints each node's CPU milliseconds per
# control step between the two (start-up excluded). Next to it: the CPU that raw EnvBatch stepping
# (2 threads) spends on the same N envs per step, measured in the same run, and the ceiling that
# this CPU puts on the loop's ratio to raw on a 2-core machine where every core is kept busy:
# raw CPU / (raw CPU + everything else the loop spends).
# Usage: bench/loop_cpu.sh [ENVS] [WINDOWS]   (run from the repository root after `make build`)
# EXTRA=manager:=humanoid_manager measures the nodelet variant (all nodes in one manager process);
# EXTRA='arg:=value ...' passes launch args (e.g. pose_in_composer:=true).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
source scripts/ros_env.sh
N=${1:-64}
WINDOWS=${2:-3}   # report periods (5 s each) measured
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
TCK=$(getconf CLK_TCK)
descendants() {  # PID -> every process below it
  local c
  for c in $(pgrep -P "$1" || true); do echo "$c"; descendants "$c"; done
}
snapshot() {  # -> lines "pid name cpu_ticks minor_faults" of every process the launch started (nodes, rosout, master)
  local p
  for p in $(descendants "$pid"); do
    awk -v p="$p" -v n="$(cat "/proc/$p/comm" 2>/dev/null)" '{ print p, n, $14 + $15, $10 }' "/proc/$p/stat" 2>/dev/null || true
  done
}
raw=$("$BUILD/bench/sim_throughput" --seconds 2 --rounds 1 --envs "$N" --raw-only 2>/dev/null | awk -F'|' '/ODE  N envs, 2 threads/ {gsub(/ /,"",$3); print $3}')
csv="$OUT/summary.csv"
LAUNCH=${LAUNCH:-pipeline.launch}
# shellcheck disable=SC2086  # EXTRA is a list of launch args
timeout 300 roslaunch humanoid_skills "$LAUNCH" num_envs:="$N" summary_csv:="$csv" ${EXTRA:-} >"$OUT/log" 2>&1 &
pid=$!
part="$csv.partial"               # sim_node renames it to $csv when it ends
rows() { [ -f "$part" ] && wc -l <"$part" || echo 0; }
wait_rows() {  # wait until the summary has $1 lines (header included), at most 120 s
  for _ in $(seq 1 2400); do [ "$(rows)" -ge "$1" ] && return 0; sleep 0.05; done
  echo "loop_cpu: sim_node wrote no progress row; see the launch log:" >&2; cat "$OUT/log" >&2; exit 1
}
# Start-up is over at the first progress row that reports 100 steps or more (the sim holds with
# damping until every subscriber is there).
a=2
while :; do
  wait_rows "$a"
  [ "$(sed -n "${a}p" "$part" | cut -d, -f1)" -ge 100 ] && break
  a=$((a + 1))
done
snapshot >"$OUT/a"
b=$((a + WINDOWS))
wait_rows "$b"
snapshot >"$OUT/b"
read -r dt dsteps step0 <<<"$(awk -F, -v a="$a" -v b="$b" 'NR == a { s0 = $1; t0 = $2 } NR == b { s1 = $1; t1 = $2 } END { print t1 - t0, s1 - s0, s0 }' "$part")"
kill -INT "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
echo "loop_cpu: $LAUNCH ${EXTRA:-}, $N envs, CPU ms per control step between sim_node's first progress row (step $step0)"
echo "and $WINDOWS report periods later ($dsteps steps in $dt s)"
echo
echo "| node | CPU ms per step | page faults per step |"
echo "|---|---:|---:|"
join <(sort "$OUT/a") <(sort "$OUT/b") | awk -v tck="$TCK" -v ds="$dsteps" '
  { ms = ($6 - $3) / tck * 1000 / ds; pf = ($7 - $4) / ds; name[NR] = $2; v[NR] = ms; f[NR] = pf; tot += ms; ftot += pf }
  END { for (i = 1; i <= NR; i++) printf "| %s | %.3f | %.1f |\n", name[i], v[i], f[i]; printf "| all processes of the launch | %.3f | %.1f |\n", tot, ftot; print tot > "'"$OUT"'/total"; }'
awk -v n="$N" -v r="$raw" -v wall="$dt" -v ds="$dsteps" -v tot="$(cat "$OUT/total")" 'BEGIN {
  rawcpu = 2 * n / r * 1000
  printf "\nraw EnvBatch, 2 threads: %.0f env-steps/s = %.3f CPU ms per step of %d envs (2 cores x wall)\n", r, rawcpu, n
  printf "loop: %.0f env-steps/s (ratio %.2f), %.3f CPU ms per step in all nodes = %.2f cores busy\n", ds * n / wall, ds * n / wall / r, tot, tot * ds / wall / 1000
  printf "ceiling of the ratio with this CPU on 2 busy cores: %.2f\n", rawcpu / (rawcpu + (tot - rawcpu > 0 ? tot - rawcpu : 0))
}'
