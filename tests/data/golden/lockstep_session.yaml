# The scenario of the golden transcript test (tests/service/golden_transcript_test.cpp):
# one vessel off Livorno harbour with every sensor (the seed's 4 Hz laser, a
# small sonar, a noisy GPS), the random current and wind fields, waves from
# the wind, traffic boats and a shallow, and a scheduled fault. Its served
# output is pinned byte for byte in lockstep_session.txt: edit this file only
# together with a deliberate re-recording.
name: "golden-lockstep"
duration_s: 4
seed: 13
origin: {lat_deg: 43.55, lon_deg: 10.28}
world:
  map: livorno
  boats:
    - {x_m: 430, y_m: 1180, heading_deg: 200, speed_mps: 1.0, length_m: 8, width_m: 2.5, height_m: 1.2}
    - {x_m: 700, y_m: 1200, heading_deg: 300, speed_mps: 2.0, length_m: 14, width_m: 4, height_m: 2.0}
  shallows:
    - {x_m: 420, y_m: 1140, axis_deg: 30, length_m: 12, width_m: 6, depth_m: 1.0}
vessel:
  name: hydronet
  model: surge_yaw
  initial: {x_m: 400, y_m: 1150, heading_deg: 30, speed_mps: 0.5}
  control:
    mode: navigation
    navigation: {lookahead_m: 10, compensation: course}
    mission:
      - {mode: follow_line, flag: new_wp, wp1: {x_m: 400, y_m: 1200}, wp2: {x_m: 900, y_m: 1450}, cruise_speed_mps: 1.5, min_speed_mps: 1.0}
  sensors:
    laser: {preset: seed, range_noise_std_m: 0.02}
    sonar: {sector_deg: 90, scanlines: 8, bins: 16, range_slow_m: 25, range_fast_m: 50}
    gps: {rate_hz: 2, position_std_m: 0.5, sog_std_mps: 0.05, cog_std_deg: 1}
    compass: {rate_hz: 10, heading_std_deg: 0.5}
    depth: {rate_hz: 5, std_m: 0.05}
environment:
  current: {mode: auto}
  wind: {mode: auto}
  waves: {mode: from_wind, depth_m: 15}
outputs:
  timeseries: false
  track_plot: false
faults:
  - {kind: sensor_frozen, t_s: 1.0, duration_s: 0.5, sensor: gps}
