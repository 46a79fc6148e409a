# ODAR-like fixed-tilt octorotor
# Source: ../shared/reference/paper-configurations.md (paper Figs. 2-3). As there,
# every vector is a unit vector: positions are the reference's values normalized
# (X1 and X2 do not depend on scale); directions are normalized again on loading.
name: odar_fix
description: "ODAR-like fixed-tilt octorotor"
arms:
  - position_m: [0.857099128711, -0.364267129702, 0.364267129702]
    thrust_direction: [0.684359569124, 0.251602782766, 0.684359569124]
  - position_m: [0.857099128711, 0.364267129702, 0.364267129702]
    thrust_direction: [0.684359569124, 0.251602782766, -0.684359569124]
  - position_m: [0.857099128711, -0.364267129702, -0.364267129702]
    thrust_direction: [0.684359569124, -0.251602782766, 0.684359569124]
  - position_m: [0.857099128711, 0.364267129702, -0.364267129702]
    thrust_direction: [0.684359569124, -0.251602782766, -0.684359569124]
  - position_m: [-0.857099128711, -0.364267129702, 0.364267129702]
    thrust_direction: [-0.684359569124, 0.251602782766, 0.684359569124]
  - position_m: [-0.857099128711, 0.364267129702, 0.364267129702]
    thrust_direction: [-0.684359569124, 0.251602782766, -0.684359569124]
  - position_m: [-0.857099128711, -0.364267129702, -0.364267129702]
    thrust_direction: [-0.684359569124, -0.251602782766, 0.684359569124]
  - position_m: [-0.857099128711, 0.364267129702, -0.364267129702]
    thrust_direction: [-0.684359569124, -0.251602782766, -0.684359569124]
