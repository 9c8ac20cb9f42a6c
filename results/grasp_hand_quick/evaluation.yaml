scenario: grasp_hand_quick
checkpoint: models/grasp_hand_quick.pt
object: cube_small
robot: humanoid_full72
representation: chwsc(6)
command: roslaunch humanoid_skills evaluate.launch scenario_file:=models/grasp_hand_quick.scenario.yaml checkpoint:=models/grasp_hand_quick.pt episodes:=128 seed:=1001
episodes: 128
success_rate: 0.734375
mean_episode_return: 1069.2237771356952
pelvis_height_max_mean: 0.22452423116192222
pelvis_height_end_mean: 0.22452423116192222
penetration:
  robot_object:
    p50: 0.0018000000000000002
    p99: 0.0053500000000000006
    max: 0.024678666144609451
    env_steps: 21549
  robot_ground:
    p50: 0.00085000000000000006
    p99: 0.0027500000000000003
    max: 0.019072150811553001
    env_steps: 15005
  object_ground:
    p50: 0.0015
    p99: 0.0052500000000000003
    max: 0.018503552302718163
    env_steps: 23103
milestone_pass_rate:
  hand_object_proximity: 0.6328125
  interior_normal_alignment: 1
  finger_object_proximity: 0.734375
  object_finger_proximity: 0.9296875
  encapsulation: 0.9140625
  contact_fraction: 0.9765625
milestone_pass_at_end_rate:
  hand_object_proximity: 0.2578125
  interior_normal_alignment: 0.9765625
  finger_object_proximity: 0.6484375
  object_finger_proximity: 0.8671875
  encapsulation: 0.8515625
  contact_fraction: 0.7109375
milestone_first_step_mean:
  hand_object_proximity: 44.185185185185183
  interior_normal_alignment: 0.6640625
  finger_object_proximity: 93.925531914893611
  object_finger_proximity: 56.512605042016808
  encapsulation: 47.196581196581199
  contact_fraction: 58.600000000000001
