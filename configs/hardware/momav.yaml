# The MOMAV drone's actuator hardware on I2C (../shared/reference/hardware-protocol.md).
# The codec (src/hardware/momav_codec.*) reads addresses, slots and permutations
# from here; packet layouts are fixed by the firmware. docs/flight.md.
bus: /dev/i2c-8
motor_controller:
  address: 0x09
  # wire slot k of throttle[6], curr[6], rpm[6] belongs to arm slot_arms[k]
  slot_arms: [1, 0, 5, 4, 3, 2]
  failsafe_timeout_s: 0.25   # firmware stops the ESCs after this long without a throttle write
arm_controllers:
  - address: 0x10
    slot_arms: [5, 4]        # setpoint1/position1 = arm 5, setpoint2/position2 = arm 4
  - address: 0x11
    slot_arms: [0, 3]
  - address: 0x12
    slot_arms: [1, 2]
watchdog_hold_s: 0.2         # a controller keeps its watchdog flag raised this long
# Actuator failure detection from telemetry (src/flight/failure_detector.hpp, docs/faults.md).
failure_detection:
  motor_min_throttle: 0.10                # motors commanded below this are not checked
  motor_min_rpm_per_throttle: 8000        # failed: rpm < 8000 x throttle ...
  motor_min_current_per_throttle_A: 8.0   # ... and current < 8 A x throttle ...
  motor_hold_s: 0.02                      # ... for 20 ms
  motor_spinup_s: 0.06                    # not checked for 60 ms after rising above motor_min_throttle
  arm_max_error_rad: 0.25                 # jammed: > 0.25 rad from the set-point ...
  arm_stalled_speed_rad_s: 0.5            # ... while turning slower than 0.5 rad/s ...
  arm_hold_s: 0.04                        # ... for 40 ms
  grace_after_arming_s: 0.3               # no checks right after arming
