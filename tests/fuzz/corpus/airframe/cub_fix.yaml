# Cube with fixed-tilt arms (after Brescianini's omnidirectional design)
# Source: ../shared/reference/paper-configurations.md (paper Figs. 2-3). As there,
# every vector is a unit vector: positions are the reference's values normalized
# (X1 and X2 do not depend on scale); directions are normalized again on loading.
name: cub_fix
description: "Cube with fixed-tilt arms (after Brescianini's omnidirectional design)"
arms:
  - position_m: [0.57735026919, 0.57735026919, 0.57735026919]
    thrust_direction: [-0.788675134595, 0.211324865405, 0.57735026919]
  - position_m: [-0.57735026919, 0.57735026919, 0.57735026919]
    thrust_direction: [0.211324865405, 0.788675134595, -0.57735026919]
  - position_m: [0.57735026919, -0.57735026919, 0.57735026919]
    thrust_direction: [-0.211324865405, -0.788675134595, -0.57735026919]
  - position_m: [-0.57735026919, -0.57735026919, 0.57735026919]
    thrust_direction: [0.788675134595, -0.211324865405, 0.57735026919]
  - position_m: [0.57735026919, 0.57735026919, -0.57735026919]
    thrust_direction: [0.788675134595, -0.211324865405, 0.57735026919]
  - position_m: [-0.57735026919, 0.57735026919, -0.57735026919]
    thrust_direction: [-0.211324865405, -0.788675134595, -0.57735026919]
  - position_m: [0.57735026919, -0.57735026919, -0.57735026919]
    thrust_direction: [0.211324865405, 0.788675134595, -0.57735026919]
  - position_m: [-0.57735026919, -0.57735026919, -0.57735026919]
    thrust_direction: [-0.788675134595, 0.211324865405, 0.57735026919]
