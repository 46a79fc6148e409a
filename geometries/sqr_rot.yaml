# Planar square with rotating arms
# Source: ../shared/reference/paper-configurations.md (paper Figs. 2-3). Vectors are
# normalized on loading; X1 and X2 do not depend on scale.
name: sqr_rot
description: "Planar square with rotating arms"
arms:
  - position_m: [1, 1, 0]
    rotation_axis: [1, 1, 0]
  - position_m: [1, -1, 0]
    rotation_axis: [1, -1, 0]
  - position_m: [-1, -1, 0]
    rotation_axis: [-1, -1, 0]
  - position_m: [-1, 1, 0]
    rotation_axis: [-1, 1, 0]
