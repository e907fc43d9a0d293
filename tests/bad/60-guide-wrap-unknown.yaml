# The wrap sense is cw or ccw.
# expect: pins.e.wrap = "left"
# expect: cw or ccw
pulleygen: 1
name: optimal
joint:
  range_deg: 90             # joint range Θ
  pulley_radius: 13         # r1, radius of the joint pulley (Pulley 2)
  upper_pulley_radius: 15   # for the predicted upper-joint coupling angle
pins:
  f: [-45, 2]
  e: {at: [36, -20], diameter: 3, wrap: left, travel_deg: -90}
arc_bc:
  l_oc: 36                  # |OC|, mm
  dc: -0.09                 # mm per degree: r(β) = l_oc + dc·β_deg
solver:
  method: paper
  steps: 450
  first_convexity_point: arc2
  unsolvable: clamp
