pattern: risley
density: dense
prisms:
  - {deviation_deg: 17.6, rate_hz: 121.3}
  - {deviation_deg: 17.6, rate_hz: -78.9}
integration_time_s: 1.0e6
