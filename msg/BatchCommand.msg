# Joint torques for num_envs envs, for the BatchState with the same `step`. Written by the
# composer (or a test / scripted driver). Flat row-major.
std_msgs/Header header
uint64 step                      # id of the BatchState this command answers (lock-step key)
uint32 num_envs                  # N, must equal the sim's num_envs
uint32 num_joints                # A, actuated joints in SimDescription.actuated_joint_names order
float32[] effort                 # (N x A) N m; clamped to each joint's torque limit; a row with NaN/Inf is rejected
float32[] pd_target              # (N x A) rad, or empty: PD targets of the joints whose pd_mask is 1 (their effort
uint8[] pd_mask                  # is then ignored): the sim applies clamp(kp (q* - q) - kd qd, +-tau_max) every
                                 # physics step, gains from the robot YAML's pd: section; both empty or both N x A
uint64 held_joint_steps          # composer: env-joint-steps its watchdog has held (owner silent) since start
uint64[] action_step             # composer: per policy (OwnerMap.policies order), the step of the action it merged
                                 # (its latest at or before `step`; older than `step` when the policy answered late)
uint8[] policy_held              # composer: per policy, 1 where the watchdog held its joints this step (no action
                                 # within watchdog_steps); both arrays empty from other writers
