flight: {setpoint_relaxation: {enabled: false, bisection_steps: 60, checks_per_tick: 128}}
