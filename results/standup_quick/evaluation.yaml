scenario: standup_quick
checkpoint: models/standup_quick.pt
object: cube
robot: humanoid_full72
representation: none
command: roslaunch humanoid_skills evaluate.launch scenario_file:=models/standup_quick.scenario.yaml checkpoint:=models/standup_quick.pt episodes:=64 seed:=1001
episodes: 64
success_rate: 0
mean_episode_return: 267.61220739638782
pelvis_height_max_mean: 0.45488894148729742
pelvis_height_end_mean: 0.31677069747820497
penetration:
  robot_object:
    p50: 0.0013000000000000002
    p99: 0.021000000000000001
    max: 0.086787290871143341
    env_steps: 644
  robot_ground:
    p50: 0.0012000000000000001
    p99: 0.0087000000000000011
    max: 0.05539625883102417
    env_steps: 22365
  object_ground:
    p50: 0.00075000000000000002
    p99: 0.0019500000000000001
    max: 0.012430517934262753
    env_steps: 23392
milestone_pass_rate:
  rolled_over: 0.96875
  kneel: 0.640625
  stand: 0
  walk: 0
milestone_pass_at_end_rate:
  rolled_over: 0.5625
  kneel: 0.140625
  stand: 0
  walk: 0
milestone_first_step_mean:
  rolled_over: 137.24193548387098
  kneel: 228.2439024390244
  stand: .nan
  walk: .nan
walk:
  gate: stand
  min_distance: 1
  walked_rate: 0
  distance_mean: 0
