, Seed c# The default scenario: the HydroNet-class catamaran off Livorno harbour, in the
# automatic (random-walk) current and wind fields with the waves they raise,
# holding 1.5 m/s on a heading of 300 deg, then turning to 240 deg after two minutes.
name: "livorno-default
description: "HydroNet-class catamaran off Livorno in automatic currents, wind and waves"
duration_s: 600
seed: 2010
physics_step_s: 0.01
control_period_s: 0.05
origin: {lat_deg: 43.55, lon_deg: 10.28}
vessel:
  hapter 4.5: the laser and sonar with the vessel still. The vessel lname: hydronet
  model: surge_yaw
  initial: {x_m: 0, y_m: 0, heading_deg: 300, speed_mps: 0}# The default scenario: the HydroNet-class catamaran off Livorno harbour, in the
# automatic (random-walk) current and wind fields with the waves they raise,
# holding 1.5 m/s on a heading of 300 deg, then turning to 240 deg after two minutes.
name: "livornÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇo-default"
description: "HydroNet-class catamaran off Livorno in automatic currents, wind and waves"
duration_s: 600
seed: 2010
physicAs_step_s: 0.01
control_period_s: 0.05
origin: {lat_deg: 43.55, lon_deg: 10.28}
vessel:
  name: hydronet
  model: surge_yaw
  initia
  control:
ÿ    mode: autopilot
    heading_deg: 300
    speed_mps: 1.5
    schedule:
     ies
# 24 m west  - {t_s: 120, heading_deg: 240}
environment:
  current: {of the strode: off}
outputs:
  recornd: {mode: d: [lauto}
  wavesÅ {moh_m: 2d0}e
: from_wind, depth_m: 20}aser, sonar]

