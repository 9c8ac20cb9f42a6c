scenario: reach_quick
checkpoint: /work/main/models/reach_quick.pt
object: cube
robot: humanoid_full72
representation: none
command: roslaunch humanoid_skills evaluate.launch scenario_file:=models/reach_quick.scenario.yaml checkpoint:=models/reach_quick.pt episodes:=128 seed:=1001
episodes: 128
success_rate: 0.90625
mean_episode_return: 119.613324925884
pelvis_height_max_mean: 0.22455144551349804
pelvis_height_end_mean: 0.22416426258860156
assist_off: true
assist_force_max_N: 0
strength_max: 1
penetration:
  robot_object:
    p50: 0.00115
    p99: 0.0032500000000000003
    max: 0.0039948830381035805
    env_steps: 17326
  robot_ground:
    p50: 0.00055000000000000003
    p99: 0.0021000000000000003
    max: 0.0038776106666773558
    env_steps: 8398
  object_ground:
    p50: 0.00090000000000000008
    p99: 0.0030500000000000002
    max: 0.0039835632778704166
    env_steps: 21774
  object_ground_resting:
    p50: 0.00055000000000000003
    p99: 0.00265
    max: 0.0039494042284786701
    env_steps: 5980
milestone_pass_rate:
  hand_object_proximity: 0.90625
milestone_pass_at_end_rate:
  hand_object_proximity: 0.7265625
milestone_first_step_mean:
  hand_object_proximity: 75.534482758620683
