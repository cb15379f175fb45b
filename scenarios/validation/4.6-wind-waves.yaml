# Thesis chapter 4.6: the vessel still, a manual wind of 18 kn blowing toward 0 deg
# (from south to north). Expected waves: amplitude 0.92 m, period 6.74 s, length 67.64 m
# (Pierson-Moskowitz amplitude and period, Hunt's wave length at 20 m depth).
name: "4.6-wind-waves"
description: "Vessel still, manual wind 18 kn toward 0 deg: the waves it raises (thesis chapter 4.6)"
duration_s: 120
seed: 1
physics_step_s: 0.01
control_period_s: 0.05
vessel:
  name: hydronet
  model: surge_yaw
  initial: {x_m: 0, y_m: 0, heading_deg: 0, speed_mps: 0}
  control: {mode: direct, rudder_deg: 0, nL_rpm: 0, nR_rpm: 0}
environment:
  current: {mode: manual, speed_kn: 0, toward_deg: 0}
  wind: {mode: manual, speed_kn: 18, toward_deg: 0}
  waves: {mode: from_wind, depth_m: 20}
