name: hex_fix
description: "Planar hexagon with alternately +-30 degree tilted arms"
arms:
  - position_m: [1, 0, 0]
    thrust_direction: [0, -0.5, 0.866025403784]
  - position_m: [0.5, 0.866025403784, 0]
    thrust_direction: [-0.433012701892, 0.25, 0.866025403784]
  - position_m: [-0.5, 0.866025403784, 0]
    thrust_direction: [0.433012701892, 0.25, 0.866025403784]
  - position_m: [-1, 0, 0]
    thrust_direction: [-6.12323399574e-17, -0.5, 0.866025403784]
  - position_m: [-0.5, -0.866025403784, 0]
    thrust_direction: [-0.433012701892, 0.25, 0.866025403784]
  - position_m: [0.5, -0.866025403784, 0]
    thrust_direction: [0.433012701892, 0.25, 0.866025403784]
