# Scripted `pose` policy that closes a hand: every flexion joint toward its upper limit at full
# stiffness (a = clamp(kp (q* - q) - kd qd, -1, 1) saturates while the fingers are open), the
# abduction joints at 0. For a hand that holds an object the grasp policy closed around it
# (config/composed_trained.yaml, policy grasp_fingers with pose_config set to this file).
kp: 8.0     # 1/rad
kd: 0.1     # s/rad
targets:
  r_thumb_cmc_abd: 0.8
  r_thumb_cmc_flex: 0.8
  r_thumb_mcp: 1.2
  r_thumb_ip: 1.4
  r_index_mcp_flex: 1.6
  r_index_pip: 1.8
  r_index_dip: 1.4
  r_middle_mcp_flex: 1.6
  r_middle_pip: 1.8
  r_middle_dip: 1.4
  r_ring_mcp_flex: 1.6
  r_ring_pip: 1.8
  r_ring_dip: 1.4
  r_little_mcp_flex: 1.6
  r_little_pip: 1.8
  r_little_dip: 1.4
