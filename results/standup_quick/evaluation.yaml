scenario: standup_quick
checkpoint: /work/main/models/standup_quick.pt
object: cube
robot: humanoid_full72
representation: none
command: roslaunch humanoid_skills evaluate.launch scenario_file:=models/standup_quick.scenario.yaml checkpoint:=models/standup_quick.pt episodes:=64 seed:=1001
episodes: 64
success_rate: 0
mean_episode_return: 251.10178180455412
pelvis_height_max_mean: 0.47286632261238992
pelvis_height_end_mean: 0.32970541634131223
assist_off: true
assist_force_max_N: 0
strength_max: 1
penetration:
  robot_object:
    p50: 0.0011000000000000001
    p99: 0.0253
    max: 0.086787134408950806
    env_steps: 663
  robot_ground:
    p50: 0.00090000000000000008
    p99: 0.0036000000000000003
    max: 0.0072740227915346622
    env_steps: 21259
  object_ground:
    p50: 0.00055000000000000003
    p99: 0.0015500000000000002
    max: 0.0039819031953811646
    env_steps: 23126
  object_ground_resting:
    p50: 0.00055000000000000003
    p99: 0.00075000000000000002
    max: 0.0039819031953811646
    env_steps: 22661
milestone_pass_rate:
  rolled_over: 0.9375
  kneel: 0.609375
  stand: 0
  walk: 0
milestone_pass_at_end_rate:
  rolled_over: 0.359375
  kneel: 0.171875
  stand: 0
  walk: 0
milestone_first_step_mean:
  rolled_over: 122.61666666666666
  kneel: 232.30769230769232
  stand: .nan
  walk: .nan
walk:
  gate: stand
  min_distance: 1
  walked_rate: 0
  distance_mean: 0
