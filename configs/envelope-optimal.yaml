# The winner of `pulleygen optimize configs/envelope-search.yaml` (stages ranked by the rotation
# check of each set's exported outline; sets failing validation dropped): Fx −45, Fy −16, Ex 35,
# Ey −40, l_oc 35, dc −0.03, r1 13, Θ 90°, N = 450. Expected: rotation-checked e_peak
# −0.000176 mm, E1 0.000011 mm (the paper's optimum: 0.11350 mm; the envelope method on the
# paper's pins 0.08347 mm); outline radius 35 mm, |Ey| 40 mm. Its closure is cut to clear the
# cable lines (docs/method.md, "Closing the outline").
pulleygen: 1
name: envelope-optimal
joint:
  range_deg: 90
  pulley_radius: 13
  upper_pulley_radius: 15
pins:
  f: [-45, -16]
  e: {y: -40}             # x = arc_bc.l_oc
arc_bc:
  l_oc: 35
  dc: -0.03
solver:
  method: envelope
  steps: 450
  first_convexity_point: arc2
  unsolvable: clamp
part:
  cable: {diameter: 1, min_bend_radius: 2}
  clearance: 0.3
  groove: {width: 1.5}
  flange: {height: 3, thickness: 2}
  bore: {diameter: 5, fit_clearance: 0.1, d_flat: 0.5}
  hub: {teeth: 20, width: 7, tooth_allowance: 0.2, set_screw: 3}
  export: {chord_tolerance: 0.005, kerf: 0}
