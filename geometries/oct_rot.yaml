# Octahedron with rotating arms (arm axis = arm direction); MOMAV's arm directions
# Source: ../shared/reference/paper-configurations.md (paper Figs. 2-3). Vectors are
# normalized on loading; X1 and X2 do not depend on scale.
name: oct_rot
description: "Octahedron with rotating arms (arm axis = arm direction); MOMAV's arm directions"
arms:
  - position_m: [0.1543, 0, 0.1091]
    rotation_axis: [0.1543, 0, 0.1091]
  - position_m: [0.0772, 0.1336, -0.1091]
    rotation_axis: [0.0772, 0.1336, -0.1091]
  - position_m: [-0.0772, 0.1336, 0.1091]
    rotation_axis: [-0.0772, 0.1336, 0.1091]
  - position_m: [-0.1543, 0, -0.1091]
    rotation_axis: [-0.1543, 0, -0.1091]
  - position_m: [-0.0772, -0.1336, 0.1091]
    rotation_axis: [-0.0772, -0.1336, 0.1091]
  - position_m: [0.0772, -0.1336, -0.1091]
    rotation_axis: [0.0772, -0.1336, -0.1091]
