# Scenario grasp_hand_quick_v6: grasp_hand_quick as it was in v6 (before v13): 3 update epochs and the log std in an Adam group of its own at 3e-4; the base of the v7-v12 trials, so their files still give the runs of docs/training.md (two 60-min runs evaluated at 0.74 and 0.29)
# Train: roslaunch humanoid_skills train.launch scenario:=grasp_hand_quick_v6   (or: make train SCENARIO=grasp_hand_quick_v6)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=grasp_hand_quick_v6 checkpoint:=<run>/best.pt
# Written over its base (base: below): only what differs from it (docs/training.md, Scenarios).
name: grasp_hand_quick_v6
base: config/scenarios/grasp_hand_quick.yaml
trainer:
  ppo: {update_epochs: 3,              # 3 epochs, not 5: the KL target then allows a ~6x higher actor rate (docs/training.md, v5)
        log_std_learning_rate: 3.0e-4} # log std in its own Adam group at CleanRL's rate (docs/training.md, v5)
sim:
  num_envs: 32                 # v6-v16 ran 32 envs per tick; grasp_hand_quick has 64 since v17 (docs/training.md, v17)
composer:
  num_envs: 32
