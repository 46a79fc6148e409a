# Cube with rotating arms (arm axis = arm direction)
# Source: ../shared/reference/paper-configurations.md (paper Figs. 2-3). As there,
# every vector is a unit vector: positions are the reference's values normalized
# (X1 and X2 do not depend on scale); directions are normalized again on loading.
name: cub_rot
description: "Cube with rotating arms (arm axis = arm direction)"
arms:
  - position_m: [0.57735026919, 0.57735026919, 0.57735026919]
    rotation_axis: [0.57735026919, 0.57735026919, 0.57735026919]
  - position_m: [-0.57735026919, 0.57735026919, 0.57735026919]
    rotation_axis: [-0.57735026919, 0.57735026919, 0.57735026919]
  - position_m: [0.57735026919, -0.57735026919, 0.57735026919]
    rotation_axis: [0.57735026919, -0.57735026919, 0.57735026919]
  - position_m: [-0.57735026919, -0.57735026919, 0.57735026919]
    rotation_axis: [-0.57735026919, -0.57735026919, 0.57735026919]
  - position_m: [0.57735026919, 0.57735026919, -0.57735026919]
    rotation_axis: [0.57735026919, 0.57735026919, -0.57735026919]
  - position_m: [-0.57735026919, 0.57735026919, -0.57735026919]
    rotation_axis: [-0.57735026919, 0.57735026919, -0.57735026919]
  - position_m: [0.57735026919, -0.57735026919, -0.57735026919]
    rotation_axis: [0.57735026919, -0.57735026919, -0.57735026919]
  - position_m: [-0.57735026919, -0.57735026919, -0.57735026919]
    rotation_axis: [-0.57735026919, -0.57735026919, -0.57735026919]
