# feature_node parameters (loaded into its private namespace by launch/sim.launch features:=true).
# Every key is optional; the values here are the defaults (FeatureConfig holds them; test_reward
# FeatureConfig.TheShippedFeaturesYamlStatesExactlyTheDefaults fails when they differ). docs/method.md §3-5. The robot and the
# object are the sim's (its latched sim_description); `object` may name it and must then agree.
objects_file: config/objects.yaml
reward_graph: config/reward/grasp.yaml   # or config/reward/standup.yaml
num_threads: 2                           # threads of the batch (envs split between them; same result as 1)
thread_spin_us: 100                      # us workers poll for the next state before sleeping

representation: chwsc       # chwsc | unconvoluted | none
degree: 6                   # CHWSC(l), 0..6
alpha: 20.0                 # 1/m, ISDF I(p) = min(1, exp(-alpha S(p))) and the score exponentials
harmonics_table: config/features/cubic_harmonics.txt
excluded_harmonics: [[2, -1], [4, -4], [4, -2], [6, -6], [6, -3]]   # (l, m); the paper's five -> 44 kept
samples: 256                # K object surface samples (curvature matching)
hand_length: 0.18           # L_hand, m
sample_weight_floor: 0.05   # curvature-matching weight of flat faces
sample_candidates: 20000
sample_seed: 1
contact_threshold: 1.0      # N, F_threshold of the contact fraction
sdf_cell: 0.0025            # m, grid SDF cell for the polyhedra
pass_finger_object: 0.7     # grasp success criterion (docs/method.md §4)
pass_object_finger: 0.5
pass_encapsulation: 0.4
