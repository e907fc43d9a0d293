# The paper optimum's pins and Arc BC (Fx −45, Fy 2, Ex 36, Ey −20, l_OC 36, dc −0.09, r1 13) with
# the envelope method at N = 450. Expected: forced over 0–9.58°, E1 0.08346 mm, rotation-checked
# e_peak 0.08347 mm against the paper method's 0.11350 mm.
pulleygen: 1
name: envelope-paper-pins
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
  method: envelope
  steps: 450
  first_convexity_point: arc2
  unsolvable: clamp
