scenario: grasp_hand_quick
checkpoint: /work/main/models/grasp_hand_quick.pt
object: cube_small
robot: humanoid_full72
representation: chwsc(6)
command: roslaunch humanoid_skills evaluate.launch scenario_file:=models/grasp_hand_quick.scenario.yaml checkpoint:=models/grasp_hand_quick.pt episodes:=128 seed:=1001
episodes: 128
success_rate: 0.75
mean_episode_return: 1008.8638687936873
pelvis_height_max_mean: 0.22452423116192222
pelvis_height_end_mean: 0.22452423116192222
assist_off: true
assist_force_max_N: 0
strength_max: 1
penetration:
  robot_object:
    p50: 0.0015500000000000002
    p99: 0.0037500000000000003
    max: 0.0062226057052612305
    env_steps: 21125
  robot_ground:
    p50: 0.00060000000000000006
    p99: 0.0026000000000000003
    max: 0.0046256901696324348
    env_steps: 13552
  object_ground:
    p50: 0.00125
    p99: 0.0038
    max: 0.0061705345287919044
    env_steps: 21674
  object_ground_resting:
    p50: 0.00050000000000000001
    p99: 0.0029499999999999999
    max: 0.0039134733378887177
    env_steps: 3232
milestone_pass_rate:
  hand_object_proximity: 0.6953125
  interior_normal_alignment: 1
  finger_object_proximity: 0.75
  object_finger_proximity: 0.9375
  encapsulation: 0.9140625
  contact_fraction: 0.9765625
milestone_pass_at_end_rate:
  hand_object_proximity: 0.2265625
  interior_normal_alignment: 0.9921875
  finger_object_proximity: 0.5703125
  object_finger_proximity: 0.890625
  encapsulation: 0.8671875
  contact_fraction: 0.671875
milestone_first_step_mean:
  hand_object_proximity: 45.303370786516851
  interior_normal_alignment: 0.6640625
  finger_object_proximity: 95.875
  object_finger_proximity: 60.133333333333333
  encapsulation: 44.222222222222221
  contact_fraction: 61.776000000000003
