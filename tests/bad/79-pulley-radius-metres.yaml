# Metres by mistake: configs/optimal.yaml with r1 written as 0.01 (10 mm). It solves (the
# pulley is just tiny) but nothing built from it is what was meant: refused with the hint.
# expect: line 8 column 18: joint.pulley_radius = 0.01: expected lengths in millimetres; 0.01 looks like metres (10 mm?)
pulleygen: 1
name: optimal
joint:
  range_deg: 90             # joint range Θ
  pulley_radius: 0.01        # r1, radius of the joint pulley (Pulley 2)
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
