# Raw outputs of one policy for num_envs envs, answering the BatchState with the same `step`.
std_msgs/Header header
uint64 step                 # step id of the BatchState the actions were computed from
string policy               # policy name (config/composition.yaml)
uint32 num_envs             # N
uint32[] joints             # the actuated-joint slots covered, in the policy's claim order (J_p)
float32[] action            # (N x J_p) in [-1, 1]; the composer scales by tau_max after decoupling
