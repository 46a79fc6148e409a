# Cube with fixed-tilt arms (after Brescianini's omnidirectional design)
# Source: ../shared/reference/paper-configurations.md (paper Figs. 2-3). Vectors are
# normalized on loading; X1 and X2 do not depend on scale.
name: cub_fix
description: "Cube with fixed-tilt arms (after Brescianini's omnidirectional design)"
arms:
  - position_m: [1, 1, 1]
    thrust_direction: [-0.788675134595, 0.211324865405, 0.57735026919]
  - position_m: [-1, 1, 1]
    thrust_direction: [0.211324865405, 0.788675134595, -0.57735026919]
  - position_m: [1, -1, 1]
    thrust_direction: [-0.211324865405, -0.788675134595, -0.57735026919]
  - position_m: [-1, -1, 1]
    thrust_direction: [0.788675134595, -0.211324865405, 0.57735026919]
  - position_m: [1, 1, -1]
    thrust_direction: [0.788675134595, -0.211324865405, 0.57735026919]
  - position_m: [-1, 1, -1]
    thrust_direction: [-0.211324865405, -0.788675134595, -0.57735026919]
  - position_m: [1, -1, -1]
    thrust_direction: [0.211324865405, 0.788675134595, -0.57735026919]
  - position_m: [-1, -1, -1]
    thrust_direction: [-0.788675134595, 0.211324865405, 0.57735026919]
