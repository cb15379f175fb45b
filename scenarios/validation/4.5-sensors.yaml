# Thesis chapter 4.5: the laser and sonar with the vessel still. The vessel lies
# 24 m west of the straight stretch of Livorno's coast south of the harbour,
# heading north, with a boat broadside 15 m ahead, a second boat 20 m to the
# north-west, a third sailing north-south 25 m to the west, and a shallow 10 m
# to port. Laser: Hokuyo UTM-30LX (30 m, 40 Hz); sonar: 180 deg, 100 lines x
# 100 bins, 25 m (a sweep takes 3.333 s).
name: "4.5-sensors"
description: "Laser and sonar, vessel still near the coast with boats and a shallow in view (thesis chapter 4.5)"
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
  wind: {mode: manual, speed_kn: 0}
  waves: {mode: off}
outputs:
  record: [laser, sonar]
