# Interaction representation, scores and rewards of num_envs envs, computed from the BatchState
# with the same `step`. Names are on the latched `feature_description` topic (FeatureDescription).
std_msgs/Header header
uint64 step                     # step id of the BatchState these were computed from
uint32 num_envs                 # N
uint32 representation_size      # D per hand: N(l) for chwsc, 80 (20 segments x [I, ux, uy, uz]) for unconvoluted, 0 for none
uint32 num_scores               # S = 6 per hand (FeatureDescription.score_names)
uint32 num_milestones           # M (FeatureDescription.milestone_names)
float32[] representation        # (N x 2 x D), hand 0 = left
float32[] scores                # (N x 2 x S), each in [0, 1] (interior-normal alignment in [-1, 1])
float32[] milestone_reward      # (N x M) r_i,t
uint8[] milestone_pass          # (N x M) 1: r_i,t >= its passing score at this step
uint8[] milestone_passed        # (N x M) 1: passed at some step of the current episode
float32[] reward                # (N) total reward r_t of the reward graph
uint8[] success                 # (N) grasp success (finger-object, object-finger proximity and encapsulation passed by one hand)
int8[] grasping_hand            # (N) 0 left, 1 right, -1 none
uint8[] done                    # (N) 1: this state starts a new episode (the previous one ended before it)
uint32 num_finger_segments      # F (SimDescription.finger_segment_links order); 0 for a robot without fingers
float32[] finger_isdf           # (N x F) I(f) = min(1, exp(-alpha S(f))) of each finger segment point
