# A scene for the GUI (docs/gui.md, docs/images): the follow-line mission off
# Livorno harbour entrance with the laser and the sonar fitted, traffic boats
# beside and across the first line, and shallows near it.
name: "gui-demo"
description: "Follow-line mission off Livorno harbour with boats, shallows, laser and sonar"
duration_s: 1700
seed: 7
origin: {lat_deg: 43.55, lon_deg: 10.28}
world:
  map: livorno
  boats:
    - {x_m: 481.4, y_m: 1260.8, heading_deg: 200, speed_mps: 0.2, length_m: 8, width_m: 2.5, height_m: 1.2}
    - {x_m: 525.1, y_m: 1240.2, heading_deg: 90, speed_mps: 0, length_m: 10, width_m: 3, height_m: 1.5}
    - {x_m: 531.8, y_m: 1293.9, heading_deg: 20, speed_mps: 0, length_m: 6, width_m: 2, height_m: 1.0}
    - {x_m: 700, y_m: 1200, heading_deg: 300, speed_mps: 2.0, length_m: 14, width_m: 4, height_m: 2.0}
    - {x_m: 800, y_m: 1500, heading_deg: 180, speed_mps: 1.5, length_m: 12, width_m: 3.5, height_m: 1.8}
    - {x_m: 300, y_m: 900, heading_deg: 45, speed_mps: 3.0, length_m: 20, width_m: 6, height_m: 3.0}
  shallows:
    - {x_m: 508.2, y_m: 1240.7, axis_deg: 30, length_m: 12, width_m: 6, depth_m: 1.0}
    - {x_m: 650, y_m: 1420, axis_deg: 120, length_m: 60, width_m: 25, depth_m: 0.8}
vessel:
  name: hydronet
  model: surge_yaw
  initial: {x_m: 400, y_m: 1150, heading_deg: 30, speed_mps: 0}
  control:
    mode: navigation
    navigation: {lookahead_m: 10, compensation: course}
    mission:
      - {mode: follow_line, flag: new_wp, wp1: {x_m: 400, y_m: 1200}, wp2: {x_m: 900, y_m: 1450}, cruise_speed_mps: 1.5, min_speed_mps: 1.0}
      - {mode: follow_line, flag: add_wp, wp1: {x_m: 900, y_m: 1450}, wp2: {x_m: 1300, y_m: 1300}, cruise_speed_mps: 1.5, min_speed_mps: 1.0}
      - {mode: follow_line, flag: add_wp, wp1: {x_m: 1300, y_m: 1300}, wp2: {x_m: 600, y_m: 900}, cruise_speed_mps: 1.5, min_speed_mps: 1.0}
  sensors:
    laser: {preset: utm30lx}
    sonar: {sector_deg: 180, scanlines: 100, bins: 100, range_slow_m: 25, range_fast_m: 50}
    gps: {rate_hz: 1}
    compass: {rate_hz: 10}
environment:
  current: {mode: manual, speed_kn: 0.5, toward_deg: 160}
  wind: {mode: manual, speed_kn: 10, from_deg: 270}
  waves: {mode: from_wind, depth_m: 15}
