# Two concentric arcs: the envelope method with dc = 0, so Arc BC is a circle of radius
# R = l_OC = 35 mm and the E cable's line is always R from O (p_E = R); the F cable's design line
# is then p_F = R − r1 = 22 mm at every angle and Arc AB is the concentric arc of radius
# R − r1. The compensation is exact whatever the pins, the kerf or the phase, as long as both
# contacts stay on their arcs: pin F low enough for the F cable to clear B (Fx −40, Fy −20),
# E below C. Arc AB runs on past −x (A at about (−12.3, −18.2)), so the paper's closure (Line DA
# to D = (0, −35)) would be concave at A and lie across the F cable from about 73° on; the
# closure is instead cut by the cable lines (docs/method.md#closing-the-outline): a straight edge
# from A, just inside the F cable's line at 90°, to Arc CD.
pulleygen: 1
name: concentric
joint:
  range_deg: 90
  pulley_radius: 13
  upper_pulley_radius: 15
pins:
  f: [-40, -20]
  e: [35, -30]
arc_bc:
  l_oc: 35
  dc: 0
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
