# Scenario grasp_hand_quick_envs64 (v17; two 60-min runs evaluated at 0.86 and 0.90 (best.pt, seeds 1 and 4), so grasp_hand_quick now has 64 envs (its seeds 2 and 3, run as grasp_hand_quick: 0.86 and 0.81) and this file resolves to the same run: docs/training.md, v17): grasp_hand_quick (v13) with 64 envs per tick instead of 32, so each PPO batch holds 64 x 32 = 2048 transitions (4 mini-batches of 512) and each tick of the lock-step loop carries twice the env-steps. v13's four 60-min runs all rose to the end of the hour with the actor's KL-adaptive rate at 2e-6 and the approximate KL at the rule's bound (0.018-0.020): per update the policy moves as far as the KL target lets it, so a batch of twice the samples takes that step with half the gradient noise; the loop's fixed cost per tick is shared by twice the envs (a small gain: side by side 1.02-1.07x the env-steps/s of 32 envs, bench/train_breakdown.sh)
# Train: roslaunch humanoid_skills train.launch scenario:=grasp_hand_quick_envs64   (or: make train SCENARIO=grasp_hand_quick_envs64)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=grasp_hand_quick_envs64 checkpoint:=<run>/best.pt
# Written over its base (base: below): only what differs from it (docs/training.md, Scenarios).
name: grasp_hand_quick_envs64
base: config/scenarios/grasp_hand_quick_v4ppo.yaml
sim:
  num_envs: 64
composer:
  num_envs: 64
