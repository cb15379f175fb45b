# Thesis chapter 4.4: navigation to a waypoint with a current of 2 kn toward 90 deg.
# The waypoint lies 300 m away at a bearing of 236.09 deg. Expected: course over
# ground 236.09 deg while the heading crabs into the current (the seed measured
# 258.58 deg), arrival, then the motors stop and the current carries the vessel east.
name: "4.4-waypoint-current"
description: "Waypoint 300 m at bearing 236.09 deg, current 2 kn toward 90 deg (thesis chapter 4.4)"
duration_s: 700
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
        wp2: {x_m: -167.375, y_m: -248.971}   # 300 m at 236.09 deg
        cruise_speed_mps: 1.5
        min_speed_mps: 1.0
        speed_reference: water
        max_yaw_rate_dps: 0
        tolerance_m: 3
environment:
  current: {mode: manual, speed_kn: 2, toward_deg: 90}
  wind: {mode: manual, speed_kn: 0}
  waves: {mode: off}
