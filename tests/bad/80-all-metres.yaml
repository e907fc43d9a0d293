# Every length in metres: the paper's optimum with r1 0.013, pins and Arc BC in metres. One
# problem says so (at r1), not one per length.
# expect: line 8 column 18: joint.pulley_radius = 0.013: expected lengths in millimetres; every length of this design (r1, l_oc, the pins) is under 0.5 mm, which looks like metres (13 mm?)
pulleygen: 1
name: optimal
joint:
  range_deg: 90
  pulley_radius: 0.013
  upper_pulley_radius: 0.015
pins:
  f: [-0.045, 0.002]
  e: [0.036, -0.020]
arc_bc:
  l_oc: 0.036
  dc: -0.00009
solver:
  method: paper
  steps: 450
