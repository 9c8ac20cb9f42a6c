# Scripted `pose` policy (policy_node mode: pose): PD toward a posture, a = clamp(kp (q* - q) - kd qd, -1, 1).
# Joints without a target aim at 0 rad clamped into their range.
kp: 2.0     # 1/rad
kd: 0.1     # s/rad
targets:    # joint -> rad; a light grip for the finger joints
  l_index_mcp_flex: 0.8
  l_middle_mcp_flex: 0.8
  l_ring_mcp_flex: 0.8
  l_little_mcp_flex: 0.8
  r_index_mcp_flex: 0.8
  r_middle_mcp_flex: 0.8
  r_ring_mcp_flex: 0.8
  r_little_mcp_flex: 0.8
