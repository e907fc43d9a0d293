# Lift-off: the cable leaves E travelling down and to the right (−45°), but the free line from
# the pulley already runs steeper than that, so turning clockwise onto the far run would take a
# negative wrap: the cable lifts off post E.
# At every angle, so the guide is wrapped on the wrong side for that travel: one finding, at the
# keys to change.
# expect: error [guides] guide E is wrapped on the wrong side (pins.e.wrap: cw)
# expect: write pins.e.wrap: ccw, or a pins.e.travel_deg the cable turns clockwise onto
pulleygen: 1
name: optimal
joint:
  range_deg: 90             # joint range Θ
  pulley_radius: 13         # r1, radius of the joint pulley (Pulley 2)
  upper_pulley_radius: 15   # for the predicted upper-joint coupling angle
pins:
  f: {at: [-45, 2], diameter: 3, wrap: ccw, travel_deg: 0}
  e: {at: [36, -20], diameter: 3, wrap: cw, travel_deg: -45}
arc_bc:
  l_oc: 36                  # |OC|, mm
  dc: -0.09                 # mm per degree: r(β) = l_oc + dc·β_deg
solver:
  method: paper
  steps: 450
  first_convexity_point: arc2
  unsolvable: clamp
