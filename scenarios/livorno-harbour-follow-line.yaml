# A follow-line mission off the entrance of Livorno harbour: four lines that
# approach the entrance from the south-west, pass it about 250 m off, and come
# back, in a light manual current and a steady breeze from the west with its waves.
name: "livorno-harbour-follow-line"
description: "Follow-line mission off Livorno harbour entrance, light current, 10 kn westerly"
duration_s: 1700
seed: 7
origin: {lat_deg: 43.55, lon_deg: 10.28}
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
      - {mode: follow_line, flag: add_wp, wp1: {x_m: 600, y_m: 900}, wp2: {x_m: 400, y_m: 1200}, cruise_speed_mps: 1.5, min_speed_mps: 1.0, tolerance_m: 3}
environment:
  current: {mode: manual, speed_kn: 0.5, toward_deg: 160}
  wind: {mode: manual, speed_kn: 10, from_deg: 270}
  waves: {mode: from_wind, depth_m: 15}
