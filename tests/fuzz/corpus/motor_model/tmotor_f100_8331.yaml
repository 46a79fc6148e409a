# Motor model (momav motor fit; format in docs/sizing.md). The table holds the
# reliable averaged stand steps at voltage_V, joined by monotone cubics: thrust T(u)
# (u = throttle 0..1), ESC input current I(T), power = I(T) * voltage_V.
# Other voltages V: T_V(u) = T(u V / voltage_V), I_V(T) = I(T) voltage_V / V.
name: "tmotor_f100_8331"
description: "T-Motor F100 2810 1100KV, 3-blade modified DJI Mavic Pro 8331, Tekko32 F4 65A ESC; paper thrust stand at 23.1 V, no slip rings"
voltage_V: 23.1
table:
  throttle: [0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6, 0.7, 0.75, 0.8]
  thrust_N: [1.45886, 2.23282, 3.07773, 4.11145, 5.20136, 6.43097, 7.69179, 8.82982, 9.87238, 10.8711, 11.5638, 12.1196]
  current_A: [0.464834, 0.976863, 1.67808, 2.5622, 3.68546, 4.96208, 6.44534, 8.12069, 10.439, 17.3003, 20.3281, 23.6944]
# Informational (derived from the above; ignored when loading):
valid_throttle: [0.2, 0.8]
valid_thrust_N: [1.459, 12.12]
thrust_constant_N: 14.07   # thrust at full throttle (extrapolated along the end tangent)
thrust_constant_extrapolated: true
# leave-one-out error: interior table points predicted from the others
fit_rms: {thrust_N: 0.1129, current_A: 0.7839}
# Thrust efficiency with slip rings relative to none, at equal thrust in the hover range (momav motor compare)
slipring_relative_efficiency: {after_esc: 0.8963, before_esc: 1.008}
fitted_from:
  - "../shared/reference/thrust-stand/no-slipring.csv"
  - "after_esc: ../shared/reference/thrust-stand/slipring-after-esc.csv"
  - "before_esc: ../shared/reference/thrust-stand/slipring-before-esc.csv"
steps:
  - {throttle: 0.2, thrust_N: 1.459, current_A: 0.4648, voltage_V: 23.32, rpm: 4130, power_W: 10.74, reliable: true}
  - {throttle: 0.25, thrust_N: 2.233, current_A: 0.9769, voltage_V: 23.31, rpm: 5119, power_W: 22.57, reliable: true}
  - {throttle: 0.3, thrust_N: 3.078, current_A: 1.678, voltage_V: 23.28, rpm: 6105, power_W: 38.76, reliable: true}
  - {throttle: 0.35, thrust_N: 4.111, current_A: 2.562, voltage_V: 23.25, rpm: 7041, power_W: 59.19, reliable: true}
  - {throttle: 0.4, thrust_N: 5.201, current_A: 3.685, voltage_V: 23.2, rpm: 7963, power_W: 85.13, reliable: true}
  - {throttle: 0.45, thrust_N: 6.431, current_A: 4.962, voltage_V: 23.17, rpm: 8818, power_W: 114.6, reliable: true}
  - {throttle: 0.5, thrust_N: 7.692, current_A: 6.445, voltage_V: 23.1, rpm: 9698, power_W: 148.9, reliable: true}
  - {throttle: 0.55, thrust_N: 8.83, current_A: 8.121, voltage_V: 23.06, rpm: 10517, power_W: 187.6, reliable: true}
  - {throttle: 0.6, thrust_N: 9.872, current_A: 10.44, voltage_V: 23, rpm: 11238, power_W: 241.1, reliable: true}
  - {throttle: 0.65, thrust_N: 9.525, current_A: 13.92, voltage_V: 22.81, rpm: 11649, power_W: 321.5, reliable: false, reason: "vibration: thrust ripple 2.46 N > 4 x median 0.27 N"}
  - {throttle: 0.7, thrust_N: 10.87, current_A: 17.3, voltage_V: 22.59, rpm: 12063, power_W: 399.6, reliable: true}
  - {throttle: 0.75, thrust_N: 11.56, current_A: 20.33, voltage_V: 22.4, rpm: 12638, power_W: 469.6, reliable: true}
  - {throttle: 0.8, thrust_N: 12.12, current_A: 23.69, voltage_V: 22.18, rpm: 13043, power_W: 547.3, reliable: true}
