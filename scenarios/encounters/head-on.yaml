# Head-on (COLREGS rule 14): a boat on the reciprocal course, dead ahead,
# 300 m away; both at 1.5 m/s. Expected with the reference avoidance: an
# alteration to starboard, CPA above the 10 m safety radius, no collision, the
# waypoint reached. Without it (--set vessel.control.navigation.avoidance.enabled=false)
# the vessel runs into the boat.
name: "encounter-head-on"
description: "head-on encounter in open water, reference avoidance on"
duration_s: 300
world:
  map: none
  boats:
    - {x_m: 300, y_m: 0, heading_deg: 180, speed_mps: 1.5, length_m: 6, width_m: 2, height_m: 1.2, draft_m: 0.6}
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
