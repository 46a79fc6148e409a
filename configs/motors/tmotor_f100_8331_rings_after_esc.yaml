# Motor model (momav motor fit; format in docs/sizing.md). The table holds the
# reliable averaged stand steps at voltage_V, joined by monotone cubics: thrust T(u)
# (u = throttle 0..1), ESC input current I(T), power = I(T) * voltage_V.
# Other voltages V: T_V(u) = T(u V / voltage_V), I_V(T) = I(T) voltage_V / V.
name: "tmotor_f100_8331_rings_after_esc"
description: "As built on MOMAV: T-Motor F100 2810 1100KV, 3-blade modified DJI Mavic Pro 8331, Tekko32 F4 65A ESC, slip rings between ESC and motor (ring loss included in the table); paper thrust stand at 23.1 V"
voltage_V: 23.1
table:
  throttle: [0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6, 0.65, 0.7, 0.75, 0.8]
  thrust_N: [1.21944, 1.82011, 2.64477, 3.47658, 4.48915, 5.54803, 6.71268, 7.79989, 9.02701, 9.76132, 10.4259, 10.7839, 11.2703]
  current_A: [0.442527, 0.888037, 1.50812, 2.30774, 3.31537, 4.50674, 5.89482, 7.43883, 9.20579, 12.0786, 15.4527, 18.5855, 21.7845]
# Informational (derived from the above; ignored when loading):
valid_throttle: [0.2, 0.8]
valid_thrust_N: [1.219, 11.27]
thrust_constant_N: 13.47   # thrust at full throttle (extrapolated along the end tangent)
thrust_constant_extrapolated: true
# leave-one-out error: interior table points predicted from the others
fit_rms: {thrust_N: 0.1002, current_A: 0.3996}
fitted_from:
  - "../shared/reference/thrust-stand/slipring-after-esc.csv"
steps:
  - {throttle: 0.2, thrust_N: 1.219, current_A: 0.4425, voltage_V: 23.22, rpm: 3804, power_W: 10.22, reliable: true}
  - {throttle: 0.25, thrust_N: 1.82, current_A: 0.888, voltage_V: 23.21, rpm: 4703, power_W: 20.51, reliable: true}
  - {throttle: 0.3, thrust_N: 2.645, current_A: 1.508, voltage_V: 23.18, rpm: 5626, power_W: 34.84, reliable: true}
  - {throttle: 0.35, thrust_N: 3.477, current_A: 2.308, voltage_V: 23.15, rpm: 6507, power_W: 53.31, reliable: true}
  - {throttle: 0.4, thrust_N: 4.489, current_A: 3.315, voltage_V: 23.11, rpm: 7390, power_W: 76.59, reliable: true}
  - {throttle: 0.45, thrust_N: 5.548, current_A: 4.507, voltage_V: 23.07, rpm: 8230, power_W: 104.1, reliable: true}
  - {throttle: 0.5, thrust_N: 6.713, current_A: 5.895, voltage_V: 23.01, rpm: 9067, power_W: 136.2, reliable: true}
  - {throttle: 0.55, thrust_N: 7.8, current_A: 7.439, voltage_V: 22.97, rpm: 9880, power_W: 171.8, reliable: true}
  - {throttle: 0.6, thrust_N: 9.027, current_A: 9.206, voltage_V: 22.92, rpm: 10725, power_W: 212.7, reliable: true}
  - {throttle: 0.65, thrust_N: 9.761, current_A: 12.08, voltage_V: 22.83, rpm: 11263, power_W: 279, reliable: true}
  - {throttle: 0.7, thrust_N: 10.43, current_A: 15.45, voltage_V: 22.6, rpm: 11740, power_W: 357, reliable: true}
  - {throttle: 0.75, thrust_N: 10.78, current_A: 18.59, voltage_V: 22.4, rpm: 12208, power_W: 429.3, reliable: true}
  - {throttle: 0.8, thrust_N: 11.27, current_A: 21.78, voltage_V: 22.22, rpm: 12674, power_W: 503.2, reliable: true}
