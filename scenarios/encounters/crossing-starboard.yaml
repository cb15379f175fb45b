# Crossing from starboard (COLREGS rules 15, 16): a boat 150 m ahead and
# 150 m to starboard sailing west; both reach (150, 0) at t = 100 s. The
# vessel is the give-way vessel. Expected with the reference avoidance: a
# turn to starboard or a slow-down, passing astern of the boat (never across
# its bow), CPA above the 10 m safety radius, no collision, the waypoint
# reached. Without it the two meet at (150, 0).
name: "encounter-crossing-starboard"
description: "crossing from starboard: the vessel gives way"
duration_s: 300
world:
  map: none
  boats:
    - {x_m: 150, y_m: 150, heading_deg: 270, speed_mps: 1.5, length_m: 6, width_m: 2, height_m: 1.2, draft_m: 0.6}
vessel:
  name: hydronet
  model: surge_yaw
  initial: {x_m: 0, y_m: 0, heading_deg: 0, speed_mps: 1.5}
  sensors:
    laser: {preset: utm30lx}
    ais: {interval_s: 2}
  control:
    mode: navigation
    navigation:
      avoidance: {enabled: true}
    mission:
      - {mode: follow_line, wp1: {x_m: 0, y_m: 0}, wp2: {x_m: 400, y_m: 0}}
environment:
  current: {mode: manual, speed_kn: 0}
  wind: {mode: manual, speed_kn: 0}
  waves: {mode: off}
outputs:
  timeseries: true
  track_plot: false
