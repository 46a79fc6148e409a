# ODAR-like fixed-tilt octorotor
# Source: ../shared/reference/paper-configurations.md (paper Figs. 2-3). Vectors are
# normalized on loading; X1 and X2 do not depend on scale.
name: odar_fix
description: "ODAR-like fixed-tilt octorotor"
arms:
  - position_m: [0.4, -0.17, 0.17]
    thrust_direction: [0.68, 0.25, 0.68]
  - position_m: [0.4, 0.17, 0.17]
    thrust_direction: [0.68, 0.25, -0.68]
  - position_m: [0.4, -0.17, -0.17]
    thrust_direction: [0.68, -0.25, 0.68]
  - position_m: [0.4, 0.17, -0.17]
    thrust_direction: [0.68, -0.25, -0.68]
  - position_m: [-0.4, -0.17, 0.17]
    thrust_direction: [-0.68, 0.25, 0.68]
  - position_m: [-0.4, 0.17, 0.17]
    thrust_direction: [-0.68, 0.25, -0.68]
  - position_m: [-0.4, -0.17, -0.17]
    thrust_direction: [-0.68, -0.25, 0.68]
  - position_m: [-0.4, 0.17, -0.17]
    thrust_direction: [-0.68, -0.25, -0.68]
