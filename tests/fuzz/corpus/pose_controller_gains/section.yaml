name: MOMAV
pose_controller:
  orientation: {P: 1.80, I: 3.60, D: 0.25, integral_limit_Nm: 0.8}
  position: {P: 100, I: 200, D: 18, integral_limit_N: 10}
