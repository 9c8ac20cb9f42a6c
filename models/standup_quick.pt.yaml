# humanoid_skills checkpoint sidecar: what the weights in the archive expect
scenario: standup_quick
seed: 1
iteration: 9217
obs_dim: 450
act_dim: 32
hidden: [256, 128]
components: [z_root, q_root, v_root, w_root, o_links, q_joints, qd_joints, a_proc, progress]
joints: [abdomen_x, abdomen_y, abdomen_z, neck_x, neck_y, neck_z, l_shoulder_x, l_shoulder_y, l_shoulder_z, l_elbow, l_wrist_x, l_wrist_y, l_wrist_z, l_hip_x, l_hip_z, l_hip_y, l_knee, l_ankle_y, l_ankle_x, r_shoulder_x, r_shoulder_y, r_shoulder_z, r_elbow, r_wrist_x, r_wrist_y, r_wrist_z, r_hip_x, r_hip_z, r_hip_y, r_knee, r_ankle_y, r_ankle_x]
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
