serial: {device: /dev/ttyS3, baud: 115200, parity: none, stop_bits: 1, read_timeout_s: 0.2}
normalisation: {raw_min: 175, raw_max: 1825}
smoothing: {threshold: 0.002, fast_gain: 0.2, slow_gain: 0.02}
link_timeout_s: 0.1
channels: {z: 0, y: 1, x: 2, arm: 9, trajectory_select: 10, trajectory_run: 11, yaw: 12, roll: 13, pitch: 15}
sticks: {x_m: [-1, 1], y_m: [1, -1], z_m: [-0.15, 0.8], yaw_deg: [90, -90], pitch_deg: [90, -90], roll_deg: [-90, 90]}
switch_threshold: 0.5
nominal: {centre_min: 0.45, centre_max: 0.55, z_max: 0.05}
arming: {max_force_xy_N: 5, max_force_up_N: 5, max_torque_Nm: 0.5}
navigation: {max_velocity_m_s: 1, max_acceleration_m_s2: 0.5, max_angular_velocity_rad_s: 1.571, max_angular_acceleration_rad_s2: 0.785, feedforward_filter: 0.1}
trajectories: {position_below: 0.25, orientation_below: 0.75, step_m: 0.5, step_deg: 180, step_s: 4, revolutions: 10, revolution_s: 8}
link_loss: {reaction: land, land_rate_m_s: 0.3, touchdown_gap_m: 0.1, touchdown_speed_m_s: 0.05, touchdown_hold_s: 0.3}
