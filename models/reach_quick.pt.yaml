# humanoid_skills checkpoint sidecar: what the weights in the archive expect
scenario: reach_quick
seed: 1
iteration: 2321
obs_dim: 51
act_dim: 7
hidden: [128, 128]
components: [z_root, q_root, o_links:own, q_joints:own, qd_joints:own, a_proc:own, progress]
joints: [r_shoulder_x, r_shoulder_y, r_shoulder_z, r_elbow, r_wrist_x, r_wrist_y, r_wrist_z]
layout:
  - {name: z_root, offset: 0, size: 1}
  - {name: q_root, offset: 1, size: 4}
  - {name: v_root, offset: 5, size: 3}
  - {name: w_root, offset: 8, size: 3}
  - {name: o_links, offset: 11, size: 222}
  - {name: q_links, offset: 233, size: 296}
  - {name: v_links, offset: 529, size: 222}
  - {name: f_fingers, offset: 751, size: 120}
  - {name: q_joints, offset: 871, size: 72}
  - {name: qd_joints, offset: 943, size: 72}
  - {name: f_joints, offset: 1015, size: 72}
  - {name: tau_thigh, offset: 1087, size: 12}
  - {name: tau_upper_arm, offset: 1099, size: 12}
  - {name: a_proc, offset: 1111, size: 72}
  - {name: a_proc_tau, offset: 1183, size: 72}
  - {name: cpg, offset: 1255, size: 16}
  - {name: progress, offset: 1271, size: 1}
# Trained 2026-12-20 on today's contacts (docs/simulation.md "Contacts", commit 2a600e4):
# `bash bench/seed_pairs.sh 15 "1" reach_quick`, 15 min alone on the AMD EPYC VM, 4.75 M env-steps; last checkpoint.
# Evaluation (128 episodes, sim seed 1001, mean actions): success 0.883 (best.pt 0.812); penetration p99
# robot-object 3.9 mm, robot-ground 3.6 mm, object-ground 3.5 mm; maxima 19.8 / 22.4 / 13.6 mm.
