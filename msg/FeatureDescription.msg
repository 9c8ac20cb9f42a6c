# Latched once by feature_node: what the indices of BatchFeatures mean.
string representation            # chwsc | unconvoluted | none
uint32 degree                    # l of CHWSC(l)
float32 alpha                    # 1/m, ISDF sharpness
string object_name
string[] representation_names    # D entries per hand (e.g. K_4^-1)
string[] score_names             # S
string[] milestone_names         # M
uint32[] milestone_levels        # (M) L_j
float32[] milestone_passing      # (M) passing scores
string reward_graph              # file the graph was read from
float32[] heading                # (2) unit walking direction of the graph's walk milestone, ground plane (world)
