# One ownership switch in one env, published by composer_node when it is applied (step boundary).
std_msgs/Header header
uint64 step                 # the step whose command first uses the new owners
uint32 env
string trigger              # rule name, "service" or "episode_start"
float32 trigger_value       # the milestone reward that triggered a rule
uint32[] joints             # actuated-joint slots whose owner changed
string[] from_policy        # (len(joints)) previous owner
string[] to_policy          # (len(joints)) new owner
string[] score_names        # FeatureDescription.milestone_names
float32[] scores            # the env's milestone rewards at the switch
