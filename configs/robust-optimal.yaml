# The winner of `pulleygen optimize configs/robust-search.yaml`, ranked by what it becomes when
# built: Fx −30, Fy −70, Ex = l_oc 20, Ey −10, dc 0, r1 13, Θ 90°, N = 450, Arc AB synthesised 1°
# past both ends of the range (solver.margin_deg). Arc BC is a circle of radius 20 about O and
# Arc AB the concentric arc of radius 20 − 13 = 7 mm, so the F cable's moment arm is p_E − r1
# wherever the pins are: the design sources (pins ±0.1 mm, outline ±0.1 mm, belt phase ±0.5°)
# leave a p95 of about 0.0007 mm (`pulleygen tolerance`), against 0.018 mm for
# configs/envelope-optimal.yaml and 0.19 mm for the paper's optimum. What is left when built is
# the rig's (r1, cable, backlash), the same for every design, and a rate trim removes all of it
# but backlash. Expected: rotation-checked e_peak +0.000025 mm.
pulleygen: 1
name: robust-optimal
joint:
  range_deg: 90
  pulley_radius: 13
  upper_pulley_radius: 15
pins:
  f: [-30, -70]
  e: {y: -10}             # x = arc_bc.l_oc
arc_bc:
  l_oc: 20
  dc: 0
solver:
  method: envelope
  steps: 450
  first_convexity_point: arc2
  unsolvable: clamp
  margin_deg: 1
part:
  cable: {diameter: 1, min_bend_radius: 2, friction: 0.15}
  clearance: 0.3
  groove: {width: 1.5}
  flange: {height: 3, thickness: 2}
  bore: {diameter: 5, fit_clearance: 0.1, d_flat: 0.5}
  hub: {teeth: 20, width: 7, tooth_allowance: 0.2, set_screw: 3}
  export: {chord_tolerance: 0.005, kerf: 0}
  round_corners: false
  print: {orientation: print, groove_flank_deg: 45}
tolerances: {pins: 0.1, outline: 0.1, pulley_radius: 0.05, phase_deg: 0.5, backlash_deg: 0.5, cable_diameter: 0.05, samples: 1000, seed: 1}
