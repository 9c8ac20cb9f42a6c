# sim_node: the joint part of BatchState (same step id, same field names), published on
# `state_joints` just before `state`, for subscribers that need only joints and episode flags
# (pose policies, composer_node): at 64 envs it is 1/9 of a BatchState to send and to deserialize.
std_msgs/Header header
uint64 step                      # control step id (= BatchState.step)
uint32 num_envs                  # N
uint32 num_joints                # J, SimDescription.joint_names order (actuated first)
float32[] joint_position         # (N x J) rad, with observation noise when randomization is on
float32[] joint_velocity         # (N x J) rad/s
uint32[] episode_step            # (N) steps since the env's last reset
uint8[] episode_start            # (N) 1: this is the first state of a new episode
