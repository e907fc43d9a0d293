# An outline that crosses itself: configs/range-120.yaml with r1 = 2 mm. The envelope method's
# Arc AB runs out past Line DA, so the closed outline crosses itself (73 pairs of edges): one
# convexity finding says so, with the count; the winding it causes (720°) and the part that
# cannot be triangulated from it follow and are counted, not listed.
# expect: error [convexity] the outline intersects itself: 73 pairs of edges cross
# expect: and 1 finding that follows from the convexity error (part): `pulleygen check --json` lists it
# absent: add up to
# absent: not listed
# absent: triangulating
# A 120° joint (docs/range.md): the winner of configs/range/120-1to1-points.yaml (scripts/range_frontier.py).
# A 1:1 belt (20-tooth hub and joint pulley) and an Arc BC spanning the whole 120°: two concentric
# arcs (dc = 0) that hold both contacts over the range.
pulleygen: 1
name: range-120
joint:
  range_deg: 120
  pulley_radius: 2
  upper_pulley_radius: 15
pins:
  f: [-30, -40]
  e: {y: -25}             # x = arc_bc.l_oc
arc_bc:
  l_oc: 36
  dc: 0
  span_deg: 120
solver:
  method: envelope
  steps: 450
  first_convexity_point: arc2
  unsolvable: clamp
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
