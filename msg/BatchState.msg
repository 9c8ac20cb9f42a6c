# State of num_envs simulated envs after `step` physics steps. Flat row-major arrays; names of
# links and joints are sent once on the latched `sim_description` topic (SimDescription).
std_msgs/Header header
uint64 step                      # control step id; the BatchCommand for this state carries the same id
uint32 num_envs                  # N
uint32 num_links                 # L, robot links in SimDescription.link_names order
uint32 num_joints                # J, all moving joints in SimDescription.joint_names order (actuated first)
uint32 num_finger_segments       # F, 40 (two hands x 20), 0 for a robot without fingers
uint32 num_ft_sensors            # S, 4: SimDescription.ft_sensor_links
uint32 num_actuated              # A, actuated joints in SimDescription.actuated_joint_names order
float32 dt                       # s, physics step
float32[] link_pose              # (N x L x 7) link frame origin m, orientation quaternion (w, x, y, z), world frame
float32[] link_twist             # (N x L x 6) linear velocity of the link origin m/s, angular velocity rad/s, world frame
float32[] joint_position         # (N x J) rad (with observation noise when randomization is on)
float32[] joint_velocity         # (N x J) rad/s (with observation noise when randomization is on)
float32[] joint_effort           # (N x J) N m, torque applied in the last step: clamped command + damping + stiffness
float32[] applied_effort         # (N x A) N m, the command the step into this state applied per actuated joint:
                                 # clamped to the joint's limit, before action noise; 0 where held, frozen or the
                                 # state starts an episode (the sim's own record, as MuJoCo keeps mjData.ctrl)
float32[] applied_action         # (N x A) applied_effort / torque limit: the processed action a_proc in [-1, 1]
float32[] finger_contact_force   # (N x F x 3) N, world frame, sum of the contact forces on each finger segment
float32[] finger_object_force    # (N x F x 3) N, world frame, the part of it from contacts with the object (contact fraction)
float32[] ft_sensor              # (N x S x 6) force N and torque N m that the parent joint applies to the sensor link, link frame
float32[] object_pose            # (N x 7) object frame origin m, quaternion (w, x, y, z), world frame
float32[] object_twist           # (N x 6) m/s, rad/s, world frame
float32[] penetration            # (N x 3) m, deepest overlap of any contact point in this state, per kind: robot-object, robot-ground, object-ground (0 without contact)
uint16[] contact_points          # (N x 3) contact points per kind, same order (0: no contact of that kind)
uint32[] episode_step            # (N) steps since the env's last reset
uint8[] episode_start            # (N) 1: this is the first state of a new episode
uint8[] reset_reason             # (N) why it started: 0 none, 1 initial, 2 episode end, 3 requested, 4 non-finite state, 5 out of bounds
uint8[] held                     # (N) 1: the last step ran without a valid command (joints held with damping)
float32[] assist_force           # (N) N, the upward assist force on sim.assist.link in the last step (0: off or not upright)
float32 strength                 # torque-limit scale of the last step (sim.strength, the strength curriculum; 1: off)
int16[] start_pose               # (N) the episode's sim.start.mix posture, in the mix's order (-1: no mix)
uint64 rejected_commands         # commands dropped since start-up (wrong size, non-finite rows, wrong step)
