# A typical OptiTrack (Motive, NatNet) setup as the simulator's motion capture
# (momav fly --sim --mocap optitrack). Sources and assumptions: docs/flight.md
# ("Motion capture in the simulator").
rate_hz: 240                # the paper's system (operator-interface.md)
latency_ms: 5.0             # mid-exposure to arrival: camera + Motive solve + NatNet/network (OptiTrack's latency page; ~6-7 ms end to end measured for a comparable Qualisys system)
jitter_ms: 0.5              # arrival jitter (network, OS), assumed
noise_position_mm: 0.1      # per axis, per frame, moving rigid body (static tests: 0.02-0.07 mm), assumed
noise_orientation_deg: 0.05 # per axis (0.1 mm over a ~0.15 m marker base), assumed
drift_position_mm: 0.2      # slow bias (calibration, temperature), assumed
drift_orientation_deg: 0.05
drift_time_constant_s: 30
drop_fraction: 0.002        # frames lost on the network, assumed
occlusion_ms: 0             # none by default; --pose-occlusion-ms adds one burst
