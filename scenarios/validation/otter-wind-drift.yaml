# The Otter drifting in a steady beam wind (docs/models.md "Hull loads"): no thrust,
# heading east, a manual 20 kn wind from the north on its port side. The wind's
# side force (Fossen 2021 10.1) settles against the sway damping and the cross-flow
# drag: 1/2 rho_a c_y A_Lw (V - v)^2 = Yv v + k v^2, so v = 0.1382 m/s to starboard
# (south), u = 0, the heading held at 90 deg by symmetry.
name: "otter-wind-drift"
description: "Otter, no thrust, beam on to a 20 kn wind: the steady drift of the wind load"
duration_s: 120
seed: 1
physics_step_s: 0.01
control_period_s: 0.05
vessel:
  name: otter
  model: fossen3dof
  initial: {x_m: 0, y_m: 0, heading_deg: 90, speed_mps: 0}
  control: {mode: direct, rudder_deg: 0, nL_rpm: 0, nR_rpm: 0}
  loads:
    wind: {}
environment:
  current: {mode: manual, speed_kn: 0, toward_deg: 0}
  wind: {mode: manual, speed_kn: 20, from_deg: 0}
  waves: {mode: off}
