# Thesis chapter 4.2: as 4.1 with a current of 2 kn toward 90 deg (from west to east).
# Expected at steady state: heading 0 deg, course 34.45 deg, SOG 1.82 m/s.
name: "4.2-autopilot-current"
description: "Autopilot 1.5 m/s, heading 0 deg, current 2 kn toward 90 deg (thesis chapter 4.2)"
duration_s: 300
seed: 1
physics_step_s: 0.01
control_period_s: 0.05
vessel:
  name: hydronet
  model: surge_yaw
  initial: {x_m: 0, y_m: 0, heading_deg: 0, speed_mps: 0}
  control:
    mode: autopilot
    heading_deg: 0
    speed_mps: 1.5
    speed_reference: water
environment:
  current: {mode: manual, speed_kn: 2, toward_deg: 90}
  wind: {mode: manual, speed_kn: 0, from_deg: 0}
  waves: {mode: from_wind}
