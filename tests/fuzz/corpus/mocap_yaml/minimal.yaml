rate_hz: 120
latency_ms: 5
