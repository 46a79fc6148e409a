# Planar hexagon with rotating arms
# Source: ../shared/reference/paper-configurations.md (paper Figs. 2-3). As there,
# every vector is a unit vector: positions are the reference's values normalized
# (X1 and X2 do not depend on scale); directions are normalized again on loading.
name: hex_rot
description: "Planar hexagon with rotating arms"
arms:
  - position_m: [1, 0, 0]
    rotation_axis: [1, 0, 0]
  - position_m: [0.5, 0.866025403784, 0]
    rotation_axis: [0.5, 0.866025403784, 0]
  - position_m: [-0.5, 0.866025403784, 0]
    rotation_axis: [-0.5, 0.866025403784, 0]
  - position_m: [-1, 0, 0]
    rotation_axis: [-1, 0, 0]
  - position_m: [-0.5, -0.866025403784, 0]
    rotation_axis: [-0.5, -0.866025403784, 0]
  - position_m: [0.5, -0.866025403784, 0]
    rotation_axis: [0.5, -0.866025403784, 0]
