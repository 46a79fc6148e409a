# Octahedron with fixed-tilt arms (after the Lynchpin design)
# Source: ../shared/reference/paper-configurations.md (paper Figs. 2-3). Vectors are
# normalized on loading; X1 and X2 do not depend on scale.
name: oct_fix
description: "Octahedron with fixed-tilt arms (after the Lynchpin design)"
arms:
  - position_m: [0.1543, 0, 0.1091]
    thrust_direction: [0, -1, 0]
  - position_m: [0.0772, 0.1336, -0.1091]
    thrust_direction: [0.288675134595, 0.5, 0.816496580928]
  - position_m: [-0.0772, 0.1336, 0.1091]
    thrust_direction: [0.866025403784, 0.5, 0]
  - position_m: [-0.1543, 0, -0.1091]
    thrust_direction: [-0.57735026919, 0, 0.816496580928]
  - position_m: [-0.0772, -0.1336, 0.1091]
    thrust_direction: [-0.866025403784, 0.5, 0]
  - position_m: [0.0772, -0.1336, -0.1091]
    thrust_direction: [0.288675134595, -0.5, 0.816496580928]
