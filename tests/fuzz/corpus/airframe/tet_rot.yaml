# Tetrahedron with rotating arms (arm axis = arm direction)
# Source: ../shared/reference/paper-configurations.md (paper Figs. 2-3). As there,
# every vector is a unit vector: positions are the reference's values normalized
# (X1 and X2 do not depend on scale); directions are normalized again on loading.
name: tet_rot
description: "Tetrahedron with rotating arms (arm axis = arm direction)"
arms:
  - position_m: [1.63299315038e-08, 0, 1]
    rotation_axis: [1.63299315038e-08, 0, 1]
  - position_m: [0.942809039282, 0, -0.333333339839]
    rotation_axis: [0.942809039282, 0, -0.333333339839]
  - position_m: [-0.471404513732, 0.816496581697, -0.333333341433]
    rotation_axis: [-0.471404513732, 0.816496581697, -0.333333341433]
  - position_m: [-0.471404513732, -0.816496581697, -0.333333341433]
    rotation_axis: [-0.471404513732, -0.816496581697, -0.333333341433]
