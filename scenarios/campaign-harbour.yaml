# A Monte-Carlo campaign scenario (docs/batch.md): a 10-minute follow-line
# mission off Livorno harbour among 20 moving boats, with the thesis's laser
# (15 m, 4 Hz) and the sonar. Every run draws its own current, wind, boat
# headings and speeds, and start point from its seed.
#   asvsim batch scenarios/campaign-harbour.yaml --seeds 1..1000 --jobs 2 --out out/campaign
name: "campaign-harbour"
description: "10-minute mission off Livorno harbour, 20 boats, laser 4 Hz and sonar, randomised sea"
duration_s: 600
seed: 1
origin: {lat_deg: 43.55, lon_deg: 10.28}
world:
  map: livorno
  boats:
    - {x_m: 300, y_m: 400, heading_deg: {uniform: [0, 360]}, speed_mps: {uniform: [0.5, 3]}, length_m: 6, width_m: 2.0, height_m: 1.2, draft_m: 0.6}
    - {x_m: 557, y_m: 403, heading_deg: {uniform: [0, 360]}, speed_mps: {uniform: [0.5, 3]}, length_m: 8, width_m: 2.5, height_m: 1.2, draft_m: 0.6}
    - {x_m: 754, y_m: 406, heading_deg: {uniform: [0, 360]}, speed_mps: {uniform: [0.5, 3]}, length_m: 10, width_m: 3.0, height_m: 1.2, draft_m: 0.6}
    - {x_m: 1011, y_m: 409, heading_deg: {uniform: [0, 360]}, speed_mps: {uniform: [0.5, 3]}, length_m: 12, width_m: 2.0, height_m: 1.2, draft_m: 0.6}
    - {x_m: 1208, y_m: 412, heading_deg: {uniform: [0, 360]}, speed_mps: {uniform: [0.5, 3]}, length_m: 6, width_m: 2.5, height_m: 1.2, draft_m: 0.6}
    - {x_m: 305, y_m: 615, heading_deg: {uniform: [0, 360]}, speed_mps: {uniform: [0.5, 3]}, length_m: 8, width_m: 3.0, height_m: 1.2, draft_m: 0.6}
    - {x_m: 562, y_m: 618, heading_deg: {uniform: [0, 360]}, speed_mps: {uniform: [0.5, 3]}, length_m: 10, width_m: 2.0, height_m: 1.2, draft_m: 0.6}
    - {x_m: 759, y_m: 621, heading_deg: {uniform: [0, 360]}, speed_mps: {uniform: [0.5, 3]}, length_m: 12, width_m: 2.5, height_m: 1.2, draft_m: 0.6}
    - {x_m: 1016, y_m: 624, heading_deg: {uniform: [0, 360]}, speed_mps: {uniform: [0.5, 3]}, length_m: 6, width_m: 3.0, height_m: 1.2, draft_m: 0.6}
    - {x_m: 1213, y_m: 627, heading_deg: {uniform: [0, 360]}, speed_mps: {uniform: [0.5, 3]}, length_m: 8, width_m: 2.0, height_m: 1.2, draft_m: 0.6}
    - {x_m: 310, y_m: 830, heading_deg: {uniform: [0, 360]}, speed_mps: {uniform: [0.5, 3]}, length_m: 10, width_m: 2.5, height_m: 1.2, draft_m: 0.6}
    - {x_m: 567, y_m: 833, heading_deg: {uniform: [0, 360]}, speed_mps: {uniform: [0.5, 3]}, length_m: 12, width_m: 3.0, height_m: 1.2, draft_m: 0.6}
    - {x_m: 764, y_m: 836, heading_deg: {uniform: [0, 360]}, speed_mps: {uniform: [0.5, 3]}, length_m: 6, width_m: 2.0, height_m: 1.2, draft_m: 0.6}
    - {x_m: 961, y_m: 839, heading_deg: {uniform: [0, 360]}, speed_mps: {uniform: [0.5, 3]}, length_m: 8, width_m: 2.5, height_m: 1.2, draft_m: 0.6}
    - {x_m: 1218, y_m: 842, heading_deg: {uniform: [0, 360]}, speed_mps: {uniform: [0.5, 3]}, length_m: 10, width_m: 3.0, height_m: 1.2, draft_m: 0.6}
    - {x_m: 315, y_m: 1045, heading_deg: {uniform: [0, 360]}, speed_mps: {uniform: [0.5, 3]}, length_m: 12, width_m: 2.0, height_m: 1.2, draft_m: 0.6}
    - {x_m: 572, y_m: 1048, heading_deg: {uniform: [0, 360]}, speed_mps: {uniform: [0.5, 3]}, length_m: 6, width_m: 2.5, height_m: 1.2, draft_m: 0.6}
    - {x_m: 769, y_m: 1001, heading_deg: {uniform: [0, 360]}, speed_mps: {uniform: [0.5, 3]}, length_m: 8, width_m: 3.0, height_m: 1.2, draft_m: 0.6}
    - {x_m: 966, y_m: 1004, heading_deg: {uniform: [0, 360]}, speed_mps: {uniform: [0.5, 3]}, length_m: 10, width_m: 2.0, height_m: 1.2, draft_m: 0.6}
    - {x_m: 1223, y_m: 1007, heading_deg: {uniform: [0, 360]}, speed_mps: {uniform: [0.5, 3]}, length_m: 12, width_m: 2.5, height_m: 1.2, draft_m: 0.6}
vessel:
  name: hydronet
  model: surge_yaw
  initial: {x_m: {uniform: [180, 220]}, y_m: {uniform: [180, 220]}, heading_deg: {uniform: [0, 90]}, speed_mps: 0}
  sensors:
    laser: {preset: seed}
    sonar: {sector_deg: 180, scanlines: 100, bins: 100}
    gps: {rate_hz: 1}
  control:
    mode: navigation
    mission:
      - {mode: follow_line, flag: new_wp, wp1: {x_m: 200, y_m: 200}, wp2: {x_m: 600, y_m: 500}, cruise_speed_mps: 1.5, min_speed_mps: 1.0}
      - {mode: follow_line, flag: add_wp, wp1: {x_m: 600, y_m: 500}, wp2: {x_m: 650, y_m: 650}, cruise_speed_mps: 1.5, min_speed_mps: 1.0}
environment:
  current: {mode: manual, speed_kn: {uniform: [0, 1.5]}, toward_deg: {uniform: [0, 360]}}
  wind: {mode: manual, speed_kn: {uniform: [0, 20]}, from_deg: {normal: {mean: 270, std: 30}}}
  waves: {mode: from_wind, depth_m: 15}
outputs:
  timeseries: false
  track_plot: false
