# Scenario grasp_hand_quick_v4ppo (v13; four 60-min runs on the AMD VM evaluated at 0.86, 0.66, 0.78, 0.58 (best.pt; the fourth as grasp_hand_quick), the best of any file, so grasp_hand_quick carries its two settings: docs/training.md, v13; with v6's 32 envs, this file is v13 as it ran, and grasp_hand_quick differs from it only in v17's 64 envs): grasp_hand_quick_v6 with v4's PPO settings back, update_epochs 5 and the log std at the actor's adaptive rate (log_std_learning_rate 0), keeping v6's frozen body. v4 (5 epochs, log std at the adaptive rate, the whole body moving) evaluated at 0.84 and 0.66; v5 changed the two PPO settings together and v6 froze the body, and v6's pair evaluated at 0.74 and 0.29. This file separates the two: the frozen body's throughput with v4's update
# Train: roslaunch humanoid_skills train.launch scenario:=grasp_hand_quick_v4ppo   (or: make train SCENARIO=grasp_hand_quick_v4ppo)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=grasp_hand_quick_v4ppo checkpoint:=<run>/best.pt
# Written over its base (base: below): only what differs from it (docs/training.md, Scenarios).
name: grasp_hand_quick_v4ppo
base: config/scenarios/grasp_hand_quick_v6.yaml
trainer:
  ppo: {update_epochs: 5, log_std_learning_rate: 0}   # v4's: 5 passes over each batch, the log std in the actor's Adam group (docs/training.md, v13)
