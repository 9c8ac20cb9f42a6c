#!/usr/bin/env bash
# bench/ppo_update: one PPO update (paper-size MLP, batch 4096, 5 epochs, 2 threads) in this C++
# trainer and in bench/ppo_update.py on Debian's python3-torch, alternated twice in one run; prints
# the best time of each and the ratio Python / C++ (>= 1.0: C++ at least as fast).
# Usage: bench/ppo_update.sh [extra args for both, e.g. --epochs 2]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
cpp=1e30; py=1e30
for round in 1 2; do
  c=$("$BUILD/bench/ppo_update" "$@" | awk '/cpp_update_s/ {print $2}')
  p=$(/usr/bin/python3 bench/ppo_update.py "$@" | awk '/python_update_s/ {print $2}')
  cpp=$(awk -v a="$cpp" -v b="$c" 'BEGIN {print (b < a) ? b : a}')
  py=$(awk -v a="$py" -v b="$p" 'BEGIN {print (b < a) ? b : a}')
  echo "round $round: C++ ${c} s, Python ${p} s"
done
awk -v c="$cpp" -v p="$py" 'BEGIN { printf "| C++ update (s) | Python update (s) | Python / C++ |\n|---:|---:|---:|\n| %.3f | %.3f | %.2fx |\n", c, p, p / c }'
