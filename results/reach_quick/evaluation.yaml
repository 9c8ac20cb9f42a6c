scenario: reach_quick
checkpoint: models/reach_quick.pt
object: cube
robot: humanoid_full72
representation: none
command: roslaunch humanoid_skills evaluate.launch scenario:=reach_quick checkpoint:=models/reach_quick.pt episodes:=128 seed:=1001
episodes: 128
success_rate: 0.875
mean_episode_return: 119.96772460427013
pelvis_height_max_mean: 0.2245505511527881
pelvis_height_end_mean: 0.22424931754358113
penetration:
  robot_object:
    p50: 0.0014
    p99: 0.0038500000000000001
    max: 0.019402844831347466
    env_steps: 18048
  robot_ground:
    p50: 0.00075000000000000002
    p99: 0.0037000000000000002
    max: 0.021620964631438255
    env_steps: 7672
  object_ground:
    p50: 0.00125
    p99: 0.0035000000000000001
    max: 0.013937611132860184
    env_steps: 22577
milestone_pass_rate:
  hand_object_proximity: 0.875
