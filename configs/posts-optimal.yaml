# The winner of configs/posts-search.yaml: the envelope method designed for 3 mm posts at both
# pins and a 1 mm cable (wrap radius (3 + 1)/2 = 2 mm), routed as a robot would: the cable
# arrives at F travelling +x and turns counter-clockwise round its post, turns clockwise round
# E's post and leaves travelling −y: Fx −40, Fy −16, Ex = l_oc 30, Ey −40, dc −0.05, r1 13,
# N = 450. Expected: rotation-checked e_peak +0.000346 mm; |Ey| = 40 mm. The figures are those
# of the rotation check with the cable wrapped on both posts.
pulleygen: 1
name: posts-optimal
joint:
  range_deg: 90
  pulley_radius: 13           # r1, the joint pulley's cable-centreline radius
  upper_pulley_radius: 15
pins:
  f: {at: [-40, -16], diameter: 3, wrap: ccw, travel_deg: 0}    # cable arrives travelling +x
  e: {y: -40, diameter: 3, wrap: cw, travel_deg: -90}         # x = l_oc; cable leaves travelling −y
arc_bc:
  l_oc: 30
  dc: -0.05
solver:
  method: envelope
  steps: 450
part:
  cable: {diameter: 1}
