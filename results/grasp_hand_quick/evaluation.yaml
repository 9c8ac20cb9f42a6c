scenario: grasp_hand_quick
checkpoint: /work/main/models/grasp_hand_quick.pt
object: cube_small
robot: humanoid_full72
representation: chwsc(6)
command: roslaunch humanoid_skills evaluate.launch scenario_file:=models/grasp_hand_quick.scenario.yaml checkpoint:=models/grasp_hand_quick.pt episodes:=128 seed:=1001
episodes: 128
success_rate: 0.796875
mean_episode_return: 1040.3599721198661
pelvis_height_max_mean: 0.22452423116192222
pelvis_height_end_mean: 0.22452423116192222
assist_off: true
assist_force_max_N: 0
penetration:
  robot_object:
    p50: 0.0018000000000000002
    p99: 0.0037500000000000003
    max: 0.0050917873159050941
    env_steps: 21646
  robot_ground:
    p50: 0.00085000000000000006
    p99: 0.0024499999999999999
    max: 0.0049912175163626671
    env_steps: 14115
  object_ground:
    p50: 0.0015
    p99: 0.0038
    max: 0.0048368419520556927
    env_steps: 23143
  object_ground_resting:
    p50: 0.00055000000000000003
    p99: 0.0025000000000000001
    max: 0.0038665120955556631
    env_steps: 3212
milestone_pass_rate:
  hand_object_proximity: 0.6953125
  interior_normal_alignment: 1
  finger_object_proximity: 0.796875
  object_finger_proximity: 0.953125
  encapsulation: 0.90625
  contact_fraction: 0.9765625
milestone_pass_at_end_rate:
  hand_object_proximity: 0.2890625
  interior_normal_alignment: 0.9765625
  finger_object_proximity: 0.6953125
  object_finger_proximity: 0.875
  encapsulation: 0.8671875
  contact_fraction: 0.671875
milestone_first_step_mean:
  hand_object_proximity: 45.752808988764045
  interior_normal_alignment: 0.6640625
  finger_object_proximity: 96.696078431372555
  object_finger_proximity: 57.73770491803279
  encapsulation: 45.043103448275865
  contact_fraction: 59.920000000000002
