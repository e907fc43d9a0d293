# Wrong side: the cable arrives at F travelling +x but is said to turn clockwise round the post,
# i.e. to pass above it; to reach the pulley it would have to turn the other way.
# One finding says so, at the key to change and with the sense to write, not a lift-off to move.
# expect: error [guides] guide F is wrapped on the wrong side (pins.f.wrap: cw)
# expect: write pins.f.wrap: ccw, or a pins.f.travel_deg the cable turns clockwise onto
# absent: lifts off guide F from
pulleygen: 1
name: optimal
joint:
  range_deg: 90             # joint range Θ
  pulley_radius: 13         # r1, radius of the joint pulley (Pulley 2)
  upper_pulley_radius: 15   # for the predicted upper-joint coupling angle
pins:
  f: {at: [-45, 2], diameter: 3, wrap: cw, travel_deg: 0}
  e: {at: [36, -20], diameter: 3, wrap: cw, travel_deg: -90}
arc_bc:
  l_oc: 36                  # |OC|, mm
  dc: -0.09                 # mm per degree: r(β) = l_oc + dc·β_deg
solver:
  method: paper
  steps: 450
  first_convexity_point: arc2
  unsolvable: clamp
