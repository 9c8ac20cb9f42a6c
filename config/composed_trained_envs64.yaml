# The composed run (config/composed_trained.yaml) with v17's one-hand grasp policy,
# models/grasp_hand_quick_envs64.pt (best.pt of the v17 seed-4 run, 0.90 in its own evaluation),
# instead of v4's models/grasp_hand_quick.pt. Only the two grasp sections differ.
#   COMPOSED_CONFIG=config/composed_trained_envs64.yaml make demo
#   roslaunch humanoid_skills demo.launch output_dir:=OUT trained:=true composed_config:=$PWD/config/composed_trained_envs64.yaml
# Measured against v4's (docs/control.md, "The composed run with the trained policies"): more envs
# grasp and switch, fewer raise the head after the switch.
name: composed_trained_envs64
base: config/composed_trained.yaml
grasp_hand: {checkpoint: models/grasp_hand_quick_envs64.pt}
grasp_fingers: {checkpoint: models/grasp_hand_quick_envs64.pt}
