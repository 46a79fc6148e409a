# O7+-like fixed-tilt heptarotor (planar heptagon)
# Source: ../shared/reference/paper-configurations.md (paper Figs. 2-3). Vectors are
# normalized on loading; X1 and X2 do not depend on scale.
name: o7p_fix
description: "O7+-like fixed-tilt heptarotor (planar heptagon)"
arms:
  - position_m: [1, 0, 0]
    thrust_direction: [0.36, -0.9, 0.25]
  - position_m: [0.623489801859, 0.781831482468, 0]
    thrust_direction: [-0.35, 0.44, 0.83]
  - position_m: [-0.222520933956, 0.974927912182, 0]
    thrust_direction: [0.29, 0.76, -0.58]
  - position_m: [-0.900968867902, 0.433883739118, 0]
    thrust_direction: [-0.81, -0.12, -0.58]
  - position_m: [-0.900968867902, -0.433883739118, 0]
    thrust_direction: [-0.37, 0.45, 0.81]
  - position_m: [-0.222520933956, -0.974927912182, 0]
    thrust_direction: [0.78, -0.57, 0.26]
  - position_m: [0.623489801859, -0.781831482468, 0]
    thrust_direction: [0.1, -0.07, -0.99]
