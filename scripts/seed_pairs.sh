#!/bin/bash
# Trains scenarios side by side over several seeds on one machine, then evaluates every run: the
# grasp ablation direction (CHWSC(6) against no representation) on one budget.
#
# usage: bash scripts/seed_pairs.sh [MINUTES] [SEEDS] [SCENARIOS]
#   MINUTES    training budget of every run (default 40); all runs share the machine equally
#   SEEDS      seeds per scenario (default "1 2"): the trainer's seed and the sim worker's
#   SCENARIOS  config/scenarios names (default "grasp_hand_quick grasp_hand_quick_none")
# Environment: OUT (default output/runs/seed_pairs_<time>), EPISODES (evaluation, default 128),
#   OBJECTS (train.launch objects:=a,b,c: one sim worker per object, for scenarios that name
#   worker_objects, e.g. grasp_hand_shapes), EVAL_OBJECTS (space-separated objects: best.pt is also
#   evaluated on each, into eval_best_<object>/, and table.md gets a row per run).
#
# Each run: output/runs/.../<scenario>_s<seed>/ (progress.csv, best.pt, checkpoints, curve.csv per
# 5 min, curve_env_steps.csv per 2 M env-steps, eval_best/, eval_last/); at the end a table of
# evaluation success per run and the mean per scenario, plus curves.png (against minutes) and
# curves_env_steps.png (against env-steps: runs of one budget can make unequal numbers of samples)
# of every run. The table leaves out a curve's last interval when it is only a run's final seconds
# (scripts/curve_line.py, as the plots do) and says so in table_notes.txt.
set -euo pipefail
cd "$(dirname "$0")/.."
MINUTES=${1:-40}
SEEDS=${2:-"1 2"}
SCENARIOS=${3:-"grasp_hand_quick grasp_hand_quick_none"}
EPISODES=${EPISODES:-128}
OBJECTS=${OBJECTS:-}
EVAL_OBJECTS=${EVAL_OBJECTS:-}
OUT=${OUT:-$PWD/output/runs/seed_pairs_$(date +%Y%m%d_%H%M%S)}
source scripts/ros_env.sh
mkdir -p "$OUT"
echo "seed_pairs: ${MINUTES} min per run, seeds [$SEEDS], scenarios [$SCENARIOS] -> $OUT"

port=11600
pids=()
runs=()
for sc in $SCENARIOS; do
  src=config/scenarios/$sc.yaml
  [ -f "$src" ] || { echo "seed_pairs: no scenario file $src (give names of config/scenarios/*.yaml)" >&2; exit 2; }
  for s in $SEEDS; do
    run=$OUT/${sc}_s$s
    mkdir -p "$run"
    # The scenario with the trainer's seed written over it (base:, docs/training.md; the sim
    # worker's seed is the launch arg).
    printf 'name: %s\nbase: %s\ntrainer: {seed: %s}\n' "$sc" "$PWD/$src" "$s" > "$run/scenario_in.yaml"
    hs_free_port $((port + 1)); port=$HS_PORT
    ROS_MASTER_URI=http://localhost:$port setsid roslaunch -p $port humanoid_skills train.launch \
      scenario_file:="$run/scenario_in.yaml" seed:="$s" manager:=worker_manager minutes:="$MINUTES" run_dir:="$run" objects:="$OBJECTS" \
      > "$run/train.log" 2>&1 &
    pids+=($!)
    runs+=("$run")
  done
done
trap 'for p in "${pids[@]}"; do kill -INT -- -$p 2>/dev/null || true; done' INT TERM
echo "seed_pairs: ${#runs[@]} runs started; progress: tail -f $OUT/*/train.log"
for p in "${pids[@]}"; do wait "$p" || true; done

last_ckpt() { ls "$1"/checkpoints/iter_*.pt 2>/dev/null | sort | tail -n 1; }
success() { awk '/^success_rate:/ {print $2}' "$1/evaluation.yaml" 2>/dev/null || true; }
# evaluate RUN CHECKPOINT NAME [OBJECT]: into RUN/NAME/ (log RUN/NAME.log) on a master port of its own.
evaluate() {
  hs_free_port $((port + 1)); port=$HS_PORT
  ROS_MASTER_URI=http://localhost:$port roslaunch -p $port humanoid_skills evaluate.launch \
    scenario_file:="$1/scenario_in.yaml" checkpoint:="$2" episodes:="$EPISODES" object:="${4:-}" run_dir:="$1/$3" \
    > "$1/$3.log" 2>&1 || true
  # roslaunch exits 0 when its required evaluator fails: the evaluation file tells.
  [ -f "$1/$3/evaluation.yaml" ] || echo "seed_pairs: evaluation of $2${4:+ on $4} failed (see $1/$3.log)" >&2
}
row() { scripts/curve_line.py "$1" 2>> "$OUT/table_notes.txt"; }   # a curve CSV's success column, one line (without a final-seconds interval)
printf "\n| run | env-steps | training success per 5 min | per 2 M env-steps | eval best.pt | eval last |\n|---|---:|---|---|---:|---:|\n" > "$OUT/table.md"
for run in "${runs[@]}"; do
  name=$(basename "$run")
  sc=${name%_s*}
  scripts/curve_table.py "$run" "$run/curve.csv" > /dev/null
  scripts/curve_table.py "$run" "$run/curve_env_steps.csv" --env-steps 2e6 > /dev/null
  steps=$(tail -n 1 "$run/progress.csv" | cut -d, -f2)
  curve=$(row "$run/curve.csv")
  curve_env=$(row "$run/curve_env_steps.csv")
  for which in best last; do
    ck=$run/best.pt
    [ $which = last ] && ck=$(last_ckpt "$run")
    evaluate "$run" "$ck" "eval_$which"
  done
  printf "| %s | %s | %s | %s | %s | %s |\n" "$name" "$steps" "$curve" "$curve_env" "$(success "$run/eval_best")" "$(success "$run/eval_last")" >> "$OUT/table.md"
done
{
  printf "\n| scenario | runs | mean eval success, best.pt | mean eval success, last |\n|---|---:|---:|---:|\n"
  for sc in $SCENARIOS; do
    for s in $SEEDS; do echo "$(success "$OUT/${sc}_s$s/eval_best") $(success "$OUT/${sc}_s$s/eval_last")"; done |
      awk -v sc="$sc" '{b += $1; l += $2; n++} END {printf "| %s | %d | %.3f | %.3f |\n", sc, n, b / n, l / n}'
  done
} >> "$OUT/table.md"
if [ -n "$EVAL_OBJECTS" ]; then
  printf "\n| run | %s |\n|---|%s\n" "$(echo $EVAL_OBJECTS | sed 's/ / | /g')" "$(for o in $EVAL_OBJECTS; do printf -- '---:|'; done)" >> "$OUT/table.md"
  for run in "${runs[@]}"; do
    line="| $(basename "$run") |"
    for o in $EVAL_OBJECTS; do
      evaluate "$run" "$run/best.pt" "eval_best_$o" "$o"
      line="$line $(success "$run/eval_best_$o") |"
    done
    echo "$line" >> "$OUT/table.md"
  done
fi
scripts/plot_training.py "$OUT/curves.png" "${runs[@]}" > /dev/null
scripts/plot_training.py --env-steps "$OUT/curves_env_steps.png" "${runs[@]}" > /dev/null
cat "$OUT/table.md"
echo "seed_pairs: table $OUT/table.md, curves $OUT/curves.png and $OUT/curves_env_steps.png"
