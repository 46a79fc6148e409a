# Octahedron with rotating arms (arm axis = arm direction); MOMAV's arm directions
# Source: ../shared/reference/paper-configurations.md (paper Figs. 2-3). As there,
# every vector is a unit vector: positions are the reference's values normalized
# (X1 and X2 do not depend on scale); directions are normalized again on loading.
name: oct_rot
description: "Octahedron with rotating arms (arm axis = arm direction); MOMAV's arm directions"
arms:
  - position_m: [0.816512985551, 0, 0.57732706885]
    rotation_axis: [0.816512985551, 0, 0.57732706885]
  - position_m: [0.408519305848, 0.706971233955, -0.577324563058]
    rotation_axis: [0.408519305848, 0.706971233955, -0.577324563058]
  - position_m: [-0.408519305848, 0.706971233955, 0.577324563058]
    rotation_axis: [-0.408519305848, 0.706971233955, 0.577324563058]
  - position_m: [-0.816512985551, 0, -0.57732706885]
    rotation_axis: [-0.816512985551, 0, -0.57732706885]
  - position_m: [-0.408519305848, -0.706971233955, 0.577324563058]
    rotation_axis: [-0.408519305848, -0.706971233955, 0.577324563058]
  - position_m: [0.408519305848, -0.706971233955, -0.577324563058]
    rotation_axis: [0.408519305848, -0.706971233955, -0.577324563058]
