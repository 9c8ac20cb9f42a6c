command: roslaunch humanoid_skills pipeline.launch trained:=true num_envs:=64 max_steps:=3001 seed:=1001 standup_checkpoint:=/work/main/models/standup_quick.pt evaluate_dir:=/work/main/results/composition_full72
episodes: 64
success_rate: 0
composition_success_rate: 0
grasped_rate: 0.75
switched_rate: 0.75
stood_rate: 0
stood_at_end_rate: 0
walked_rate: 0
held_at_end_rate: 0
criteria:
  held_height_m: 0.5
  walk_distance_m: 1
  object_off_ground: no object-ground contact point in the last state (contacts of the object with the body are not told apart from the hand's)
dropped_messages: 0
