name: cub_fix
description: "Cube with fixed-tilt arms (after Brescianini's omnidirectional design)"
arms:
  - position_m: [0.5773, 0.5773, 0.5773]
    thrust_direction: [-0.7886, 0.2113, 0.5773]
  - position_m: [-0.5773, 0.5773, 0.5773]
    thrust_direction: [0.2113, 0.7886, -0.5773]
  - position_m: [0.5773, -0.5773, 0.5773]
    thrust_direction: [-0.2113, -0.7886, -0.5773]
  - position_m: [-0.5773, -0.5773, 0.5773]
    thrust_direction: [0.7886, -0.2113, 0.5773]
  - position_m: [0.5773, 0.5773, -0.5773]
    thrust_direction: [0.7886, -0.2113, 0.5773]
  - position_m: [-0.5773, 0.5773, -0.5773]
    thrust_direction: [-0.2113, -0.7886, -0.5773]
  - position_m: [0.5773, -0.5773, -0.5773]
    thrust_direction: [0.2113, 0.7886, -0.5773]
  - position_m: [-0.5773, -0.5773, -0.5773]
    thrust_direction: [-0.7886, 0.2113, 0.5773]
