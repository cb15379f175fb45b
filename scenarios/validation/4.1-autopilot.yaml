# Thesis chapter 4.1: robot navigation via autopilot commands without sea currents.
# Expected at steady state: u = 1.5 m/s, heading 0 deg, course 0 deg, a straight track north.
name: "4.1-autopilot"
description: "Autopilot 1.5 m/s, heading 0 deg, no current (thesis chapter 4.1)"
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
environment:
  current: {mode: manual, speed_kn: 0, toward_deg: 0}
  wind: {mode: manual, speed_kn: 0, from_deg: 0}
  waves: {mode: from_wind}
