# Planar square with rotating arms
# Source: ../shared/reference/paper-configurations.md (paper Figs. 2-3). As there,
# every vector is a unit vector: positions are the reference's values normalized
# (X1 and X2 do not depend on scale); directions are normalized again on loading.
name: sqr_rot
description: "Planar square with rotating arms"
arms:
  - position_m: [0.707106781187, 0.707106781187, 0]
    rotation_axis: [0.707106781187, 0.707106781187, 0]
  - position_m: [0.707106781187, -0.707106781187, 0]
    rotation_axis: [0.707106781187, -0.707106781187, 0]
  - position_m: [-0.707106781187, -0.707106781187, 0]
    rotation_axis: [-0.707106781187, -0.707106781187, 0]
  - position_m: [-0.707106781187, 0.707106781187, 0]
    rotation_axis: [-0.707106781187, 0.707106781187, 0]
