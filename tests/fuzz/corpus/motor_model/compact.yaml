name: "f100"
description: "T-Motor F100, every field once, short lists (fits the target's -max_len)"
voltage_V: 23.1
table:
  throttle: [0.2, 0.3, 0.4, 0.5, 0.6, 0.8]
  thrust_N: [1.45886, 3.07773, 5.20136, 7.69179, 9.87238, 12.1196]
  current_A: [0.464834, 1.67808, 3.68546, 6.44534, 10.439, 23.6944]
valid_throttle: [0.2, 0.8]
valid_thrust_N: [1.459, 12.12]
thrust_constant_N: 14.07
thrust_constant_extrapolated: true
fit_rms: {thrust_N: 0.1129, current_A: 0.7839}
slipring_relative_efficiency: {after_esc: 0.8963, before_esc: 1.008}
fitted_from:
  - "no-slipring.csv"
steps:
  - {throttle: 0.2, thrust_N: 1.459, current_A: 0.4648, voltage_V: 23.32, rpm: 4130, power_W: 10.74, reliable: true}
  - {throttle: 0.65, thrust_N: 9.525, current_A: 13.92, voltage_V: 22.81, rpm: 11649, power_W: 321.5, reliable: false, reason: "vibration"}
