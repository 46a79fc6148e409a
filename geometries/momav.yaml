# The real MOMAV drone (the paper's prototype): parameters of its flight
# software, from ../shared/reference/momav-airframe.md. Body frame, metres.
name: MOMAV
description: "MOMAV prototype: octahedral hexacopter with six rotating arms"
mass_kg: 2.50            # flight software value (2.4 kg with batteries in the paper's table)
inertia_kg_m2: [0.0214, 0.0192, 0.0208]
gravity_m_s2: 9.80665
motor:
  thrust_constant_N: 13.0    # mu: thrust at full throttle (linear model f = mu u n)
  torque_constant_Nm: 0.18   # tau: drag torque at full throttle (m = tau s u n)
  max_thrust_N: 13.0
  model: tmotor_f100_8331    # its thrust-stand fit (configs/motors/): what momav fly --sim simulates
arms:
  - position_m: [0.1543, 0.0000, 0.1091]
    rotation_axis: [0.816496, 0.000000, 0.577352]
    thrust_at_zero: [-0.408248, 0.707107, 0.577350]
    spin: -1
  - position_m: [0.0772, 0.1336, -0.1091]
    rotation_axis: [0.408248, 0.707106, -0.577352]
    thrust_at_zero: [0.816497, 0.000000, 0.577350]
    spin: 1
  - position_m: [-0.0772, 0.1336, 0.1091]
    rotation_axis: [-0.408248, 0.707106, 0.577352]
    thrust_at_zero: [-0.408248, -0.707107, 0.577350]
    spin: -1
  - position_m: [-0.1543, 0.0000, -0.1091]
    rotation_axis: [-0.816496, 0.000000, -0.577352]
    thrust_at_zero: [-0.408248, 0.707107, 0.577350]
    spin: 1
  - position_m: [-0.0772, -0.1336, 0.1091]
    rotation_axis: [-0.408248, -0.707106, 0.577352]
    thrust_at_zero: [0.816497, 0.000000, 0.577350]
    spin: -1
  - position_m: [0.0772, -0.1336, -0.1091]
    rotation_axis: [0.408248, -0.707106, -0.577352]
    thrust_at_zero: [-0.408248, -0.707107, 0.577350]
    spin: 1
# Allocator settings of the flight software (paper Eqs. O, G, Alg. 1).
allocator:
  uw: 1.0          # weight of the sum of squared throttles
  upw: 1.0e4       # weight of the quadratic penalty outside the throttle band
  upl: 0.05        # throttle band lower edge
  uph: 0.95        # throttle band upper edge
  aw: 5.0e-6       # weight of the sum of squared arm velocities
  apw: 5.0e-4      # weight of the penalty on arm speed above aph
  aph_rad_s: 3.14  # arm speed bound
  du_max: 0.05     # largest throttle change per iteration
  da_max_rad: 0.05 # largest arm-angle change per iteration
  tol_G: 1.0e-3
  tol_O: 1.0e-3
  max_iter: 16
  max_fail: 4
  # Safety bounds (docs/flight.md): the world force stays in a cone around up, half-angle = the smallest
  # angle between body z and an arm axis (54.7 deg) less the margin; arm set-points move per tick by at
  # most the arm actuator's fitted rate limit x dt plus the margin (its lead at full speed, v_max / K).
  force_cone_margin_deg: 10
  force_cone_min_lift: 0
  arm_max_speed_rad_s: 14.56
  arm_step_margin_rad: 0.2
# Pose controller of the flight software (PID gains).
pose_controller:
  acceleration_feedforward: true   # m a and J a + w x J w of the set-point (docs/flight.md)
  orientation: {P: 1.80, I: 3.60, D: 0.25, integral_limit_Nm: 0.8}
  position: {P: 100, I: 200, D: 18, integral_limit_N: 10}
  max_force_N: 10      # wrench set-points beyond these are rejected (clamped)
  max_torque_Nm: 1.5
# Where the drone touches the ground (core/ground_geometry.hpp, plant/ground_contact.hpp): the legs
# carry it; the motors (the arms' positions), the propellers and the hull touching with the motors
# running is a crash. The reference gives no landing gear: assumed three legs below the lower arms
# (1, 3, 5), tips 0.22 m below the body origin; stiffness, damping and friction chosen for a firm,
# well-damped stand (not measured). Propellers: 8.3 inch (DJI Mavic Pro 8331), radius 0.105 m; the
# paper's diagonals (590 mm with, 412 mm without propellers) agree: 2 x (0.189 + 0.105) = 0.589 m.
# Hull: the top and bottom of the body between the arms' roots (assumed, not measured).
ground_contact:
  legs_m:
    - [0.0772, 0.1336, -0.22]
    - [-0.1543, 0.0000, -0.22]
    - [0.0772, -0.1336, -0.22]
  propeller_radius_m: 0.105
  hull_m:
    - [0, 0, 0.10]
    - [0, 0, -0.10]
  stiffness_N_m: 5000
  damping_N_s_m: 80
  friction: 0.5
# Flight software's reaction to a detected actuator failure that leaves the
# commanded orientation without a hover allocation (src/flight/setpoint_relaxation.hpp,
# docs/faults.md): relax the orientation set-point towards a feasible one, or land.
flight:
  # Every set-point passes this shaper (src/flight/setpoint_shaper.hpp): the navigation limits of the
  # reference (operator-interface.md), per position axis and for the rotation.
  setpoint_shaper:
    max_velocity_m_s: 1.0
    max_acceleration_m_s2: 0.5
    max_angular_velocity_rad_s: 1.571
    max_angular_acceleration_rad_s2: 0.785
  # No pose in the air: open-loop descent on the last trim, then disarm (src/flight/stale_pose_descent.hpp).
  stale_pose:
    descent_rate_m_s: 0.2
    max_acceleration_m_s2: 0.5
    ground_press_m_s2: 0.3
    ground_hold_s: 2.0
    max_descent_s: 10
    # The rotation at the loss is braked at this rate with the inertia above, the attitude dead-reckoned.
    angular_deceleration_rad_s2: 0.785
    torque_lag_s: 0.03            # arms (T + 1/K = 32 ms) and motors (20 ms) deliver a torque change
    # d(true thrust) / d(allocator's thrust) near hover: 1 while the flight maps thrust to throttle
    # through the motors' fitted curve (motor.model); about 1.8 for the fitted T-Motor flown with the
    # linear mu u output stage (--flight-motor linear). Changes from the trim are divided by it.
    thrust_increment_gain: 1.0
  setpoint_relaxation:
    thrust_reserve: 0.15     # hover must fit in 85 % of each motor's max thrust (rest: control)
    max_rate_rad_s: 0.5      # the relaxed orientation set-point turns at most this fast
    check_period_s: 0.1      # commanded orientation re-checked at 10 Hz
    bisection_steps: 10      # along the geodesic towards the nearest feasible orientation
    checks_per_tick: 8       # feasibility tests per 4 ms tick at most (scan: 16 ticks, a check: 2)
    land_rate_m_s: 0.3       # no feasible orientation: land (as the link-loss landing)
    touchdown_gap_m: 0.10
    touchdown_speed_m_s: 0.05
    touchdown_hold_s: 0.3
    # Every controlled landing levels first (src/flight/level_first_landing.hpp): height held until the
    # set-point is level and the measured tilt within 10 deg (half the legs' tip-over angle, 19.3 deg);
    # started lower than 0.15 m over the rest height and tilted, it climbs there first (a propeller
    # reaches 0.294 m from the body origin, which rests 0.22 m up: a turn needs 0.074 m, twice that).
    level_first: true
    level_tolerance_deg: 10
    turn_clearance_m: 0.15
