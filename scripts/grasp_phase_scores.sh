#!/bin/bash
# Evaluates a trained run's checkpoint while recording its features into a bag
# (evaluate.launch features_bag:=), then prints where the gate of the grasp scores (alignment, or
# the score SCORE names) is open (scripts/grasp_phase_scores.py).
#
# usage: bash scripts/grasp_phase_scores.sh RUN_DIR [CHECKPOINT]
#   RUN_DIR     a training run directory (the scenario.yaml it ran, else its scenario_in.yaml, is evaluated)
#   CHECKPOINT  default RUN_DIR/best.pt
# Environment: OUT (default RUN_DIR/phase_scores), EPISODES (default 128), PORT (default: the first free
#   port from 11690 up),
#   SCORE (default interior_normal_alignment: the score shown; grasp_phase_scores.py --score).
# Writes OUT/features.bag (~15 MB for 128 episodes of grasp_hand_quick), OUT/evaluation.{md,yaml},
# OUT/eval.log and OUT/phase_scores.md.
set -euo pipefail
cd "$(dirname "$0")/.."
RUN=${1:?usage: bash scripts/grasp_phase_scores.sh RUN_DIR [CHECKPOINT]}
CK=${2:-$RUN/best.pt}
OUT=${OUT:-$RUN/phase_scores}
EPISODES=${EPISODES:-128}
SC=$RUN/scenario.yaml
[ -f "$SC" ] || SC=$RUN/scenario_in.yaml
[ -f "$SC" ] || { echo "grasp_phase_scores: $RUN has no scenario.yaml or scenario_in.yaml (give a training run directory)" >&2; exit 2; }
[ -f "$CK" ] || { echo "grasp_phase_scores: no checkpoint $CK" >&2; exit 2; }
source scripts/ros_env.sh
if [ -z "${PORT:-}" ]; then hs_free_port 11690; PORT=$HS_PORT; fi
mkdir -p "$OUT"
ROS_MASTER_URI=http://localhost:$PORT roslaunch -p "$PORT" humanoid_skills evaluate.launch scenario_file:="$SC" \
  checkpoint:="$CK" episodes:="$EPISODES" run_dir:="$OUT" features_bag:="$OUT/features.bag" > "$OUT/eval.log" 2>&1 ||
  { echo "grasp_phase_scores: evaluation failed (see $OUT/eval.log)" >&2; exit 1; }
scripts/grasp_phase_scores.py "$OUT/features.bag" --score "${SCORE:-interior_normal_alignment}" | tee "$OUT/phase_scores.md.tmp"
mv "$OUT/phase_scores.md.tmp" "$OUT/phase_scores.md"
sed -n 3p "$OUT/evaluation.md"   # the checkpoint's row of the paper's columns
