name: MOMAV
flight:
  setpoint_relaxation:
    enabled: true
    thrust_reserve: 0.15
    max_rate_rad_s: 0.5
    check_period_s: 0.1
    bisection_steps: 10
    checks_per_tick: 8
    land_rate_m_s: 0.3
    max_acceleration_m_s2: 0.5
    touchdown_gap_m: 0.10
    touchdown_speed_m_s: 0.05
    touchdown_hold_s: 0.3
