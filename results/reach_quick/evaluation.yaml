scenario: reach_quick
checkpoint: /work/main/models/reach_quick.pt
object: cube
robot: humanoid_full72
representation: none
command: roslaunch humanoid_skills evaluate.launch scenario_file:=models/reach_quick.scenario.yaml checkpoint:=models/reach_quick.pt episodes:=128 seed:=1001
episodes: 128
success_rate: 0.859375
mean_episode_return: 120.85088550888587
pelvis_height_max_mean: 0.22455144877312705
pelvis_height_end_mean: 0.22421101358486339
assist_off: true
assist_force_max_N: 0
penetration:
  robot_object:
    p50: 0.0015
    p99: 0.0033
    max: 0.0039978302083909512
    env_steps: 18139
  robot_ground:
    p50: 0.00085000000000000006
    p99: 0.0021000000000000003
    max: 0.0039612287655472755
    env_steps: 8468
  object_ground:
    p50: 0.00125
    p99: 0.0030500000000000002
    max: 0.0039877109229564667
    env_steps: 22932
  object_ground_resting:
    p50: 0.00055000000000000003
    p99: 0.0024499999999999999
    max: 0.0038665235042572021
    env_steps: 5653
milestone_pass_rate:
  hand_object_proximity: 0.859375
milestone_pass_at_end_rate:
  hand_object_proximity: 0.7265625
milestone_first_step_mean:
  hand_object_proximity: 73.454545454545453
