# Latched once by sim_node: the names behind the indices of BatchState and BatchCommand.
string robot_name                # URDF robot name, e.g. humanoid_full72
string variant                   # robot variant (full72, passive32, nofingers32) or empty
uint32 num_envs
float32 dt                       # s
string[] link_names              # L, BatchState link order (root first)
string[] joint_names             # J, BatchState joint order (actuated joints first)
string[] actuated_joint_names    # A, BatchCommand effort order
float32[] torque_limits          # (A) N m, tau_max of each actuated joint
string[] finger_segment_links    # F, BatchState finger order (left hand 20, then right hand 20)
string[] ft_sensor_links         # S
string object_name               # object URDF robot name, empty when there is none
string robot_description         # the URDF text the sim loaded (the same as the robot_description param)
string robot_spec                # the robot YAML text it checked the URDF against; empty: a plain URDF
