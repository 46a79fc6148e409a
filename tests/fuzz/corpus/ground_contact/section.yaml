name: MOMAV
ground_contact:
  legs_m:
    - [0.0772, 0.1336, -0.22]
    - [-0.1543, 0.0000, -0.22]
    - [0.0772, -0.1336, -0.22]
  stiffness_N_m: 5000
  damping_N_s_m: 80
  friction: 0.5
