# O7+-like fixed-tilt heptarotor (planar heptagon)
# Source: ../shared/reference/paper-configurations.md (paper Figs. 2-3). As there,
# every vector is a unit vector: positions are the reference's values normalized
# (X1 and X2 do not depend on scale); directions are normalized again on loading.
name: o7p_fix
description: "O7+-like fixed-tilt heptarotor (planar heptagon)"
arms:
  - position_m: [1, 0, 0]
    thrust_direction: [0.35962259431, -0.899056485775, 0.249737912715]
  - position_m: [0.623489801859, 0.781831482468, 0]
    thrust_direction: [-0.349128267638, 0.438904107887, 0.827932748969]
  - position_m: [-0.222520933956, 0.974927912182, 0]
    thrust_direction: [0.29027589321, 0.760723030482, -0.58055178642]
  - position_m: [-0.900968867902, 0.433883739118, 0]
    thrust_direction: [-0.807219878883, -0.119588130205, -0.57800929599]
  - position_m: [-0.900968867902, -0.433883739118, 0]
    thrust_direction: [-0.370835320265, 0.451015930053, 0.811828674095]
  - position_m: [-0.222520933956, -0.974927912182, 0]
    thrust_direction: [0.779649236747, -0.569743673008, 0.259883078916]
  - position_m: [0.623489801859, -0.781831482468, 0]
    thrust_direction: [0.100250941423, -0.0701756589964, -0.992484320092]
