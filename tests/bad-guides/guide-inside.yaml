# Guide inside the pulley: a 20 mm roller at F reaches into the turning outline.
# expect: pin F (diameter 20.000 mm) collides with the pulley
pulleygen: 1
name: optimal
joint:
  range_deg: 90             # joint range Θ
  pulley_radius: 13         # r1, radius of the joint pulley (Pulley 2)
  upper_pulley_radius: 15   # for the predicted upper-joint coupling angle
pins:
  f: {at: [-45, 2], diameter: 20, wrap: ccw, travel_deg: 0}
  e: [36, -20]
arc_bc:
  l_oc: 36                  # |OC|, mm
  dc: -0.09                 # mm per degree: r(β) = l_oc + dc·β_deg
solver:
  method: paper
  steps: 450
  first_convexity_point: arc2
  unsolvable: clamp
