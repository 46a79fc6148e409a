# The radio transmitter of the paper's setup: a FrSky Taranis, its External RF
# module set to SBUS (not inverted). Every value is the real setup's default
# (../shared/reference/operator-interface.md); docs/flight.md. Read by
# src/flight/remote_config.cpp: unknown fields and channels outside 0..15 are
# errors (exit 2). Every field may be left out (then the value below applies).
serial:
  device: /dev/ttyS3       # momav fly --remote DEV / momav remote --device DEV override it
  baud: 115200             # USB passthrough (a microcontroller forwards the SBUS bytes), 8N1.
  parity: none             # A receiver wired directly (inverted in hardware): baud 100000,
  stop_bits: 1             # parity even, stop_bits 2 (8E2).
  read_timeout_s: 0.2
normalisation:             # value = (raw - raw_min) / (raw_max - raw_min), clamped to [0, 1]
  raw_min: 175             # = (raw - 175) / (2000 - 2 * 175)
  raw_max: 1825
smoothing:                 # per channel and frame: if |new - filtered| > threshold
  threshold: 0.002         #   filtered += fast_gain (new - filtered)
  fast_gain: 0.20          # else
  slow_gain: 0.02          #   filtered += slow_gain (new - filtered)
link_timeout_s: 0.1        # no valid frame for this long (or the receiver's failsafe flag): link lost
channels:                  # 0-based SBUS channel of each function
  z: 0
  y: 1
  x: 2
  arm: 9
  trajectory_select: 10
  trajectory_run: 11
  yaw: 12
  roll: 13
  pitch: 15
sticks:                    # set-point at minimum and at maximum deflection (absolute, world frame)
  x_m: [-1.0, 1.0]
  y_m: [1.0, -1.0]
  z_m: [-0.15, 0.8]
  yaw_deg: [90, -90]
  pitch_deg: [90, -90]
  roll_deg: [-90, 90]
switch_threshold: 0.5      # arm and trajectory-run switches are "up" above this
nominal:                   # the remote's nominal state (needed to arm)
  centre_min: 0.45         # x, y, yaw, pitch, roll sticks within centre_min..centre_max
  centre_max: 0.55
  z_max: 0.05              # z stick below this
arming:                    # wrench set-point (PID output without the weight) must be small to arm
  max_force_xy_N: 5.0      # |Fx|, |Fy| below
  max_force_up_N: 5.0      # Fz below (-Z is not checked, for take-off)
  max_torque_Nm: 0.5       # |torque| below, per axis
navigation:                # the set-point follows the sticks with these limits
  max_velocity_m_s: 1.0
  max_acceleration_m_s2: 0.5
  max_angular_velocity_rad_s: 1.571
  max_angular_acceleration_rad_s2: 0.785
  feedforward_filter: 0.1  # moving-average factor of the feed-forward force/torque
trajectories:              # select < position_below: position sweep; < orientation_below:
  position_below: 0.25     # orientation sweep; else continuous roll revolutions.
  orientation_below: 0.75  # The run switch (above switch_threshold) starts it from the current set-point.
  step_m: 0.5
  step_deg: 180
  step_s: 4.0
  revolutions: 10
  revolution_s: 8.0
link_loss:
  reaction: land           # land: descend at land_rate_m_s, disarm on touchdown; cut: throttle 0 (the old software)
  land_rate_m_s: 0.3
  touchdown_gap_m: 0.10    # land: touchdown when the set-point is this far below the drone
  touchdown_speed_m_s: 0.05 #   while |vz| stays below this
  touchdown_hold_s: 0.3    #   for this long (not in the reference: this software's choice)
