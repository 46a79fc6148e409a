# The paper's drone: two Swaytronic 6S 2800 mAh LiPo packs in parallel
# (paper appendix, "Drone Components"). Format: docs/sizing.md.
name: swaytronic_6s_2800_x2
description: "2 x Swaytronic 6S 2800 mAh LiPo in parallel (MOMAV)"
cells_series: 6
packs_parallel: 2
capacity_mAh: 2800      # per pack
cell_voltage_V: 3.7     # nominal LiPo cell voltage
usable_fraction: 0.8    # of the capacity (the usual 80 % LiPo rule)
