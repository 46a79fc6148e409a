name: MOMAV
description: "MOMAV, flow style"
mass_kg: 2.50
inertia_kg_m2: [0.0214, 0.0192, 0.0208]
gravity_m_s2: 9.80665
motor: {thrust_constant_N: 13.0, torque_constant_Nm: 0.18, max_thrust_N: 13.0}
arms:
  - {position_m: [0.1543, 0, 0.1091], rotation_axis: [0.8165, 0, 0.5774], thrust_at_zero: [-0.4082, 0.7071, 0.5774], spin: -1}
  - {position_m: [0.0772, 0.1336, -0.1091], rotation_axis: [0.4082, 0.7071, -0.5774], thrust_at_zero: [0.8165, 0, 0.5774], spin: 1}
  - {position_m: [-0.0772, 0.1336, 0.1091], rotation_axis: [-0.4082, 0.7071, 0.5774], thrust_at_zero: [-0.4082, -0.7071, 0.5774], spin: -1}
  - {position_m: [-0.1543, 0, -0.1091], rotation_axis: [-0.8165, 0, -0.5774], thrust_at_zero: [-0.4082, 0.7071, 0.5774], spin: 1}
  - {position_m: [-0.0772, -0.1336, 0.1091], rotation_axis: [-0.4082, -0.7071, 0.5774], thrust_at_zero: [0.8165, 0, 0.5774], spin: -1}
  - {position_m: [0.0772, -0.1336, -0.1091], rotation_axis: [0.4082, -0.7071, -0.5774], thrust_at_zero: [-0.4082, -0.7071, 0.5774], spin: 1}
