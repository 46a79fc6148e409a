# Cube with rotating arms (arm axis = arm direction)
# Source: ../shared/reference/paper-configurations.md (paper Figs. 2-3). Vectors are
# normalized on loading; X1 and X2 do not depend on scale.
name: cub_rot
description: "Cube with rotating arms (arm axis = arm direction)"
arms:
  - position_m: [1, 1, 1]
    rotation_axis: [1, 1, 1]
  - position_m: [-1, 1, 1]
    rotation_axis: [-1, 1, 1]
  - position_m: [1, -1, 1]
    rotation_axis: [1, -1, 1]
  - position_m: [-1, -1, 1]
    rotation_axis: [-1, -1, 1]
  - position_m: [1, 1, -1]
    rotation_axis: [1, 1, -1]
  - position_m: [-1, 1, -1]
    rotation_axis: [-1, 1, -1]
  - position_m: [1, -1, -1]
    rotation_axis: [1, -1, -1]
  - position_m: [-1, -1, -1]
    rotation_axis: [-1, -1, -1]
