#!/usr/bin/env bash
# bench/train_breakdown: end-to-end training env-steps/s of a scenario (default grasp_hand_quick)
# and where the trainer's wall time goes: waiting for the workers (physics + features + composer +
# transport), building observations, inference, PPO update. The wait is split with the physics and
# feature costs per env-step measured in the same run (bench/sim_throughput raw stepping on 2
# threads, bench/features_cost's feature_node path); the rest of the wait is transport and the
# composer.  Usage: bench/train_breakdown.sh [SCENARIO] [ITERATIONS]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
source scripts/ros_env.sh
SCENARIO=${1:-grasp_hand_quick}
ITERS=${2:-40}
RUN=$(mktemp -d)/run
timeout 900 roslaunch humanoid_skills train.launch scenario:="$SCENARIO" run_dir:="$RUN" iterations:="$ITERS" ${MANAGER:+manager:=$MANAGER} ${HOSTED:+pose_in_composer:=$HOSTED} >"$RUN.log" 2>&1 || true
# The run's resolved scenario (base: chain merged; sim is its first section).
ENVS=$(awk '/^  num_envs:/ {print $NF; exit}' "$RUN/scenario.yaml")
RAW=$("$BUILD/bench/sim_throughput" --seconds 2 --rounds 1 --envs "$ENVS" --raw-only 2>/dev/null | awk -F'|' '/ODE  N envs, 2 threads/ {gsub(/ /,"",$3); print $3}')
FEAT=$("$BUILD/bench/features_cost" --seconds 1 | awk -F'|' '/BatchScorer::compute/ {gsub(/ /,"",$3); print $3}')
# Skip the first 5 iterations (start-up), sum the rest.
awk -F, -v raw="$RAW" -v feat="$FEAT" -v envs="$ENVS" -v scen="$SCENARIO" '
  NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
  NR > 6 { n += 1; steps += $col["env_steps"] - prev; wait += $col["t_wait_s"]; obs += $col["t_obs_s"];
           inf += $col["t_infer_s"]; upd += $col["t_update_s"] }
  { prev = $col["env_steps"] }
  END {
    total = wait + obs + inf + upd
    phys = steps / raw; fe = steps * feat * 1e-6; rest = wait - phys - fe
    printf "train_breakdown: %s, %d envs, %d iterations measured\n\n", scen, envs, n
    printf "| | value |\n|---|---:|\n"
    printf "| end-to-end training env-steps/s | %.0f |\n", steps / total
    printf "| raw EnvBatch env-steps/s (2 threads, same run) | %.0f |\n\n", raw
    printf "| part | s | share |\n|---|---:|---:|\n"
    printf "| physics (env-steps / raw rate) | %.2f | %.1f %% |\n", phys, 100 * phys / total
    printf "| features (feature_node path, 1 thread) | %.2f | %.1f %% |\n", fe, 100 * fe / total
    printf "| transport + composer + pose policy (rest of the wait) | %.2f | %.1f %% |\n", rest, 100 * rest / total
    printf "| observation building | %.2f | %.1f %% |\n", obs, 100 * obs / total
    printf "| inference | %.2f | %.1f %% |\n", inf, 100 * inf / total
    printf "| PPO update | %.2f | %.1f %% |\n", upd, 100 * upd / total
  }' "$RUN/progress.csv"
