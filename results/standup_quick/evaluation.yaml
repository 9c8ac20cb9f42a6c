scenario: standup_quick
checkpoint: /work/main/models/standup_quick.pt
object: cube
robot: humanoid_full72
representation: none
command: roslaunch humanoid_skills evaluate.launch scenario_file:=models/standup_quick.scenario.yaml checkpoint:=models/standup_quick.pt episodes:=64 seed:=1001
episodes: 64
success_rate: 0
mean_episode_return: 253.7929186120582
pelvis_height_max_mean: 0.48768468201160431
pelvis_height_end_mean: 0.33132288279011846
assist_off: true
assist_force_max_N: 0
penetration:
  robot_object:
    p50: 0.0013500000000000001
    p99: 0.01635
    max: 0.086787134408950806
    env_steps: 822
  robot_ground:
    p50: 0.0012000000000000001
    p99: 0.0037500000000000003
    max: 0.0095475343987345695
    env_steps: 21351
  object_ground:
    p50: 0.00069999999999999999
    p99: 0.0018500000000000001
    max: 0.0039379703812301159
    env_steps: 23604
  object_ground_resting:
    p50: 0.00069999999999999999
    p99: 0.0010500000000000002
    max: 0.0038954205811023712
    env_steps: 22967
milestone_pass_rate:
  rolled_over: 0.96875
  kneel: 0.65625
  stand: 0
  walk: 0
milestone_pass_at_end_rate:
  rolled_over: 0.4375
  kneel: 0.0625
  stand: 0
  walk: 0
milestone_first_step_mean:
  rolled_over: 120.96774193548387
  kneel: 231.11904761904762
  stand: .nan
  walk: .nan
walk:
  gate: stand
  min_distance: 1
  walked_rate: 0
  distance_mean: 0
