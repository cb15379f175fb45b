# Thesis chapter 4.6: as 4.5 (scenarios/validation/4.5-sensors.yaml) with a manual
# wind of 18 kn toward 0 deg: waves of 0.92 m, 6.74 s, 67.64 m pitch and roll the
# vessel, so the laser's beam plane tilts: beams pointing down meet the sea
# surface, beams pointing up may pass over the 1 m coast.
name: "4.6-sensors-waves"
description: "As 4.5 with a manual wind of 18 kn toward 0 deg: the laser sees the sea surface (thesis chapter 4.6)"
duration_s: 20
seed: 1
origin: {lat_deg: 43.5508, lon_deg: 10.3051}
world:
  map: livorno
  coast_height_m: 1
  boats:
    - {x_m: 15, y_m: 0, heading_deg: 90, speed_mps: 0, length_m: 8, width_m: 2.5, height_m: 1.2, draft_m: 0.6}
    - {x_m: 14.14, y_m: -14.14, heading_deg: 0, speed_mps: 0, length_m: 6, width_m: 2, height_m: 1.0, draft_m: 0.5}
    - {x_m: 40, y_m: -25, heading_deg: 180, speed_mps: 1.0, length_m: 10, width_m: 3, height_m: 1.5, draft_m: 0.8}
  shallows:
    - {x_m: 0, y_m: -10, axis_deg: 0, length_m: 6, width_m: 4, depth_m: 0.2}
vessel:
  name: hydronet
  model: surge_yaw
  initial: {x_m: 0, y_m: 0, heading_deg: 0, speed_mps: 0}
  control: {mode: direct, rudder_deg: 0, nL_rpm: 0, nR_rpm: 0}
  sensors:
    laser: {preset: utm30lx}
    sonar: {sector_deg: 180, scanlines: 100, bins: 100, range_slow_m: 25, range_fast_m: 50}
    gps: {rate_hz: 1}
    compass: {rate_hz: 10}
    depth: {rate_hz: 5}
environment:
  current: {mode: manual, speed_kn: 0}
  wind: {mode: manual, speed_kn: 18, toward_deg: 0}
  waves: {mode: from_wind, depth_m: 20}
outputs:
  record: [laser, sonar]
