#!/usr/bin/env bash
# The main job: a bounded headless lock-step run of the composed pipeline (8 envs of the 72-DoF
# humanoid and a cube, 3000 steps = 15 s of sim time): sim_node, feature_node (CHWSC(6), scores,
# grasp reward), the grasp and stand-up policies (the trained ones of models/ when present) and
# composer_node (joint ownership, switching on the grasp, finger decoupling).
# Then every trained checkpoint in models/ runs on its own scenario (evaluate.launch: mean actions,
# 64 episodes): the paper's columns are printed and the score-passing curve plotted. Last, a short
# report of the composed run (scripts/episode_report.py) next to its video.
# Prints env-steps per second and where its output went.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
source scripts/ros_env.sh
STEPS=${STEPS:-3000}
ENVS=${ENVS:-8}
OUT=${OUT:-$PWD/output/demo_$(date +%Y%m%d_%H%M%S)}
mkdir -p "$OUT"
echo "demo: $ENVS envs x $STEPS steps, output in $OUT"
# With both trained policies in models/, the composed run is launch/pipeline.launch trained:=true: the
# one-hand grasp policy reaches and grasps, and in each env whose grasp meets the docs/method.md §4 criterion
# the composer's rule hands the body to the stand-up policy while the grasp policy keeps the right
# fingers. Without them, the grasp policies are scripted (`pose`), no env meets the grasp rule, and
# at SWITCH_STEP the demo asks the composer, through its switch_ownership service, for the switch
# that rule would make (stop grasp_all, start grasp_fingers + standup_body), the way an operator
# switches controllers.
GRASP=models/grasp_hand_quick.pt
STANDUP=models/standup_quick.pt
launch_args=()
# COMPOSED_CONFIG=FILE: the composed run's sections from FILE instead of config/composed_trained.yaml
# (e.g. a file of `base: config/composed_trained.yaml` that names another grasp checkpoint).
COMPOSED_CONFIG=${COMPOSED_CONFIG:-}
if [ -f "$GRASP" ] && [ -f "$GRASP.yaml" ] && [ -f "$STANDUP" ] && [ -f "$STANDUP.yaml" ]; then
  launch_args=(trained:=true)
  SWITCH_STEP=${SWITCH_STEP:-0}
  echo "demo: trained policies $GRASP (grasp: right arm + hand, then the right fingers) and $STANDUP (stand-up: body),"
  echo "      switched per env by the composer when the grasp succeeds (config/compositions/composed_trained.yaml)"
elif [ -f "$STANDUP" ] && [ -f "$STANDUP.yaml" ]; then
  launch_args=(standup_policy:=checkpoint standup_checkpoint:="$PWD/$STANDUP")
  SWITCH_STEP=${SWITCH_STEP:-300}
  echo "demo: stand-up policy $STANDUP (trained); grasp policies: pose (scripted), switched at step $SWITCH_STEP"
else
  SWITCH_STEP=${SWITCH_STEP:-300}
  echo "demo: stand-up and grasp policies: pose (scripted), switched at step $SWITCH_STEP; no $GRASP, $STANDUP"
fi
if [ -n "$COMPOSED_CONFIG" ]; then
  [ -f "$COMPOSED_CONFIG" ] || { echo "demo: COMPOSED_CONFIG=$COMPOSED_CONFIG: no such file" >&2; exit 2; }
  if [ "${launch_args[0]:-}" = "trained:=true" ]; then
    launch_args+=(composed_config:="$(realpath "$COMPOSED_CONFIG")")
    echo "demo: the composed run's sections (and so its checkpoints) from $COMPOSED_CONFIG instead of config/composed_trained.yaml"
  else
    echo "demo: COMPOSED_CONFIG is for the run with both trained models ($GRASP, $STANDUP); ignored" >&2
  fi
fi
scripts/roslaunch_checked humanoid_skills demo.launch output_dir:="$OUT" num_envs:="$ENVS" max_steps:="$STEPS" "${launch_args[@]}" \
  >"$OUT/roslaunch.log" 2>&1 &
launch_pid=$!
if [ "$SWITCH_STEP" -gt 0 ]; then
  scripts/switch_at_step.py "$SWITCH_STEP" --stop grasp_all --start grasp_fingers standup_body --timeout 120 \
    >"$OUT/switch.log" 2>&1 || echo "demo: the forced switch did not happen; see $OUT/switch.log" >&2
  cat "$OUT/switch.log"
fi
launch_rc=0
wait "$launch_pid" || launch_rc=$?
grep -E "sim_node: (done|progress)|composer_node: step" "$OUT/roslaunch.log" | sed 's/\x1b\[[0-9;]*m//g' | tail -n 12 || true
if [ "$launch_rc" -ne 0 ] || [ ! -f "$OUT/summary.csv" ]; then
  grep "roslaunch_checked:" "$OUT/roslaunch.log" >&2 || true
  echo "demo: FAILED (a node failed or no summary); see $OUT/roslaunch.log" >&2
  tail -n 30 "$OUT/roslaunch.log" >&2
  exit 1
fi
rate=$(tail -n 1 "$OUT/summary.csv" | cut -d, -f3)
echo "demo: env-steps per second (whole run, incl. ROS transport): ${rate%.*}"
echo "demo: outputs:"
echo "  $OUT/summary.csv   progress rows (step, wall time, env-steps/s, mean pelvis height, counters)"
echo "  $OUT/demo_states.bag  the first BatchStates and commands (rosbag info / rostopic echo -b; replay.launch)"
echo "  $OUT/demo.bag      every step's BatchFeatures, the owner map, ownership switches and descriptions"
echo "  $OUT/env0.avi       video of env 0 (render_node, MJPG, 20 frames per sim second, real time)"
echo "  $OUT/frames/       PNG frames of env 0 every 500 steps"
echo "  $OUT/roslaunch.log console log"

# Trained policies (models/*.pt with their sidecars), each on the scenario it ships with
# (models/<name>.scenario.yaml: the resolved scenario of the run that trained it).
for model in models/*.pt; do
  [ -f "$model.yaml" ] || continue
  scenario=$(awk '/^scenario:/ {print $2}' "$model.yaml")
  scenario_file="$PWD/${model%.pt}.scenario.yaml"
  [ -f "$scenario_file" ] || scenario_file="$PWD/config/scenarios/$scenario.yaml"
  eval_dir="$OUT/eval_$scenario"
  echo
  echo "demo: trained policy $model on $scenario_file (64 episodes, mean actions)"
  roslaunch humanoid_skills evaluate.launch scenario_file:="$scenario_file" checkpoint:="$PWD/$model" run_dir:="$eval_dir" \
    episodes:=64 >"$OUT/eval_$scenario.log" 2>&1 || true
  if [ -f "$eval_dir/evaluation.md" ]; then
    cat "$eval_dir/evaluation.md"
    scripts/plot_score_passing.py "$eval_dir/score_passing.csv" "$eval_dir/score_passing.png" "$scenario: $model" >/dev/null || true
    echo "  $eval_dir/{evaluation.md,evaluation.yaml,score_passing.csv,score_passing.png}"
  else
    echo "demo: evaluation of $model FAILED; see $OUT/eval_$scenario.log" >&2
    exit 1
  fi
done

# The short report of the composed run (milestone curve and switches from demo.bag, evaluations).
report=$(scripts/episode_report.py "$OUT") || { echo "demo: report FAILED" >&2; exit 1; }
echo
echo "demo: video  $OUT/env0.avi"
echo "demo: report $report (figure: $OUT/score_passing_composed.png)"
