# humanoid_skills checkpoint sidecar: what the weights in the archive expect
scenario: grasp_hand_quick
seed: 2
iteration: 10573
obs_dim: 319
act_dim: 27
hidden: [256, 128]
components: [z_root, q_root, o_links:own, f_fingers:own, chwsc, q_joints:own, qd_joints:own, a_proc:own, progress]
joints: [r_shoulder_x, r_shoulder_y, r_shoulder_z, r_elbow, r_wrist_x, r_wrist_y, r_wrist_z, r_thumb_cmc_abd, r_thumb_cmc_flex, r_thumb_mcp, r_thumb_ip, r_index_mcp_abd, r_index_mcp_flex, r_index_pip, r_index_dip, r_middle_mcp_abd, r_middle_mcp_flex, r_middle_pip, r_middle_dip, r_ring_mcp_abd, r_ring_mcp_flex, r_ring_pip, r_ring_dip, r_little_mcp_abd, r_little_mcp_flex, r_little_pip, r_little_dip]
layout:
  - {name: z_root, offset: 0, size: 1}
  - {name: q_root, offset: 1, size: 4}
  - {name: v_root, offset: 5, size: 3}
  - {name: w_root, offset: 8, size: 3}
  - {name: o_links, offset: 11, size: 222}
  - {name: q_links, offset: 233, size: 296}
  - {name: v_links, offset: 529, size: 222}
  - {name: f_fingers, offset: 751, size: 120}
  - {name: chwsc, offset: 871, size: 88}
  - {name: q_joints, offset: 959, size: 72}
  - {name: qd_joints, offset: 1031, size: 72}
  - {name: f_joints, offset: 1103, size: 72}
  - {name: tau_thigh, offset: 1175, size: 12}
  - {name: tau_upper_arm, offset: 1187, size: 12}
  - {name: a_proc, offset: 1199, size: 72}
  - {name: a_proc_tau, offset: 1271, size: 72}
  - {name: cpg, offset: 1343, size: 16}
  - {name: progress, offset: 1359, size: 1}
# Trained 2026-12-20 on today's contacts (docs/simulation.md "Contacts"): seed 2 of
# `bash bench/seed_pairs.sh 60 "1 2" grasp_hand_quick` (60 min side by side with seed 1, at commit b5322e8,
# 12.6 M env-steps), resumed alone for 30 min more (`train.launch resume:=... minutes:=90`, at cfade47, with
# capsule_box_end_points) to 21.7 M env-steps; this is its last checkpoint (iteration 10573).
# Evaluation (128 episodes, sim seed 1001, mean actions): success 0.742 (best.pt of the same run 0.734);
# penetration p99 robot-object 5.5 mm, robot-ground 2.6 mm, object-ground 5.3 mm; maxima 24.7 / 19.1 / 17.8 mm.
