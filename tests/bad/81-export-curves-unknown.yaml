# The optimum of the reference paper (section 3.2): Fx −45, Fy 2, Ex 36, Ey −20, l_OC 36,
# dc −0.09, r1 13, Θ 90°, N = 450. Expected: satisfied, e_peak 0.113497 mm.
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
  first_convexity_point: arc2
  unsolvable: clamp
part:
  export: {chord_tolerance: 0.005, curves: splines}
# expect: part.export.curves
# expect: line 21 column 44
# expect: unknown variant `splines`, expected `arcs` or `polylines`
