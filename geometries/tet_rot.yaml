# Tetrahedron with rotating arms (arm axis = arm direction)
# Source: ../shared/reference/paper-configurations.md (paper Figs. 2-3). Vectors are
# normalized on loading; X1 and X2 do not depend on scale.
name: tet_rot
description: "Tetrahedron with rotating arms (arm axis = arm direction)"
arms:
  - position_m: [1e-08, 0, 0.61237244]
    rotation_axis: [1e-08, 0, 0.61237244]
  - position_m: [0.57735027, 0, -0.20412415]
    rotation_axis: [0.57735027, 0, -0.20412415]
  - position_m: [-0.28867513, 0.5, -0.20412415]
    rotation_axis: [-0.28867513, 0.5, -0.20412415]
  - position_m: [-0.28867513, -0.5, -0.20412415]
    rotation_axis: [-0.28867513, -0.5, -0.20412415]
