# The joint -> policy table of every env (latched; republished whenever it changes).
std_msgs/Header header
uint64 step
string[] policies           # index -> policy name
uint32 num_envs             # N
uint32 num_joints           # A, actuated joints (SimDescription.actuated_joint_names)
int16[] owner               # (N x A) policy index owning each joint
