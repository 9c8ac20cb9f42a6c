# Finger decoupling for short (200-step) episodes: config/decoupling.yaml's windows scaled by 1/20
# (3000 -> 150 steps of schedule): start at step 40, individual windows of 5 steps, group windows of 25.
schedule: individual
start: 40
individual_window: 5
group_window: 25
order: [thumb_cmc_abd, index_mcp_abd, middle_mcp_abd, ring_mcp_abd, little_mcp_abd,
        thumb_cmc_flex, index_mcp_flex, middle_mcp_flex, ring_mcp_flex, little_mcp_flex,
        thumb_mcp, index_pip, middle_pip, ring_pip, little_pip,
        thumb_ip, index_dip, middle_dip, ring_dip, little_dip]
groups: [[thumb_cmc_abd, index_mcp_abd, middle_mcp_abd, ring_mcp_abd, little_mcp_abd],
         [thumb_cmc_flex, index_mcp_flex, middle_mcp_flex, ring_mcp_flex, little_mcp_flex],
         [thumb_mcp, index_pip, middle_pip, ring_pip, little_pip],
         [thumb_ip, index_dip, middle_dip, ring_dip, little_dip]]
