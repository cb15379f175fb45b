# Thesis chapter 4.3: navigation to a waypoint without sea currents.
# Cruise 1.5 m/s, minimum 1.0 m/s, "maximum heading speed 0 deg/s" (0 = the
# autopilot's own limit). The waypoint lies 300 m away at a bearing of 25 deg.
# Expected: a straight track (course 24-26 deg), speed >= 1.0 m/s until arrival,
# steady rudder varying less than 1 deg, the motors stopped after arrival.
name: "4.3-waypoint"
description: "Waypoint 300 m at bearing 25 deg, cruise 1.5 m/s, min 1.0 m/s, no current (thesis chapter 4.3)"
duration_s: 260
seed: 1
vessel:
  name: hydronet
  model: surge_yaw
  initial: {x_m: 0, y_m: 0, heading_deg: 0, speed_mps: 0}
  control:
    mode: navigation
    mission:
      - mode: waypoint
        flag: new_wp
        wp2: {x_m: 271.892, y_m: 126.785}    # 300 m at 25 deg
        cruise_speed_mps: 1.5
        min_speed_mps: 1.0
        speed_reference: water
        max_yaw_rate_dps: 0
        tolerance_m: 3
environment:
  current: {mode: manual, speed_kn: 0}
  wind: {mode: manual, speed_kn: 0}
  waves: {mode: off}
