# A synthesis margin asked of the paper's method (the envelope method's option).
pulleygen: 1
name: optimal
joint:
  range_deg: 90             # joint range Θ
  pulley_radius: 13         # r1, radius of the joint pulley (Pulley 2)
  upper_pulley_radius: 15   # for the predicted upper-joint coupling angle
pins:
  f: [-45, 2]               # pin F (x, y), mm
  e: [36, -20]              # pin E (x, y), mm
arc_bc:
  l_oc: 36                  # |OC|, mm
  dc: -0.09                 # mm per degree: r(β) = l_oc + dc·β_deg
solver:
  method: paper
  steps: 450
  margin_deg: 1
  first_convexity_point: arc2
  unsolvable: clamp
# expect: solver.margin_deg = 1
# expect: line 17 column 15
# expect: 0 with method: paper
