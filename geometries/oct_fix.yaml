# Octahedron with fixed-tilt arms (after the Lynchpin design)
# Source: ../shared/reference/paper-configurations.md (paper Figs. 2-3). As there,
# every vector is a unit vector: positions are the reference's values normalized
# (X1 and X2 do not depend on scale); directions are normalized again on loading.
name: oct_fix
description: "Octahedron with fixed-tilt arms (after the Lynchpin design)"
arms:
  - position_m: [0.816512985551, 0, 0.57732706885]
    thrust_direction: [0, -1, 0]
  - position_m: [0.408519305848, 0.706971233955, -0.577324563058]
    thrust_direction: [0.288675134595, 0.5, 0.816496580928]
  - position_m: [-0.408519305848, 0.706971233955, 0.577324563058]
    thrust_direction: [0.866025403784, 0.5, 0]
  - position_m: [-0.816512985551, 0, -0.57732706885]
    thrust_direction: [-0.57735026919, 0, 0.816496580928]
  - position_m: [-0.408519305848, -0.706971233955, 0.577324563058]
    thrust_direction: [-0.866025403784, 0.5, 0]
  - position_m: [0.408519305848, -0.706971233955, -0.577324563058]
    thrust_direction: [0.288675134595, -0.5, 0.816496580928]
