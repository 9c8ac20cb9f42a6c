# Finger joint decoupling (docs/method.md §6; paper Fig. "Finger joint decoupling schedules").
# The composer applies it to the outputs of whichever policy owns the finger joints.
schedule: individual     # individual | group | none
start: 800               # step of the first window
individual_window: 100   # individual: joint k of the order below decouples over [start + 100 k, start + 100 (k + 1)]
group_window: 500        # group: each group decouples over 500 steps, one after the other
# Proximal-to-distal order of one hand's 20 finger joints (names without the l_/r_ side prefix); the
# same joint of both hands decouples together. Groups by joint type: abduction, base flexion,
# middle, distal.
order: [thumb_cmc_abd, index_mcp_abd, middle_mcp_abd, ring_mcp_abd, little_mcp_abd,
        thumb_cmc_flex, index_mcp_flex, middle_mcp_flex, ring_mcp_flex, little_mcp_flex,
        thumb_mcp, index_pip, middle_pip, ring_pip, little_pip,
        thumb_ip, index_dip, middle_dip, ring_dip, little_dip]
groups: [[thumb_cmc_abd, index_mcp_abd, middle_mcp_abd, ring_mcp_abd, little_mcp_abd],
         [thumb_cmc_flex, index_mcp_flex, middle_mcp_flex, ring_mcp_flex, little_mcp_flex],
         [thumb_mcp, index_pip, middle_pip, ring_pip, little_pip],
         [thumb_ip, index_dip, middle_dip, ring_dip, little_dip]]
