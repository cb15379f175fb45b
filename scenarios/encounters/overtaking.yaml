# Overtaking (COLREGS rule 13): a slow boat (0.5 m/s) 80 m ahead on the same
# course, on the vessel's track. The vessel is the overtaking (give-way)
# vessel and may pass on either side. Expected with the reference avoidance:
# a manoeuvre, CPA above the 10 m safety radius, no collision, the waypoint
# reached.
name: "encounter-overtaking"
description: "overtaking a slow boat on the same course"
duration_s: 300
world:
  map: none
  boats:
    - {x_m: 80, y_m: 0, heading_deg: 0, speed_mps: 0.5, length_m: 6, width_m: 2, height_m: 1.2, draft_m: 0.6}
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
