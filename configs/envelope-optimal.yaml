# The best envelope design found over configs/envelope-search.yaml's ranges, ranked by the
# rotation check of the exported outline (tests/envelope_search.rs): Fx −55, Fy −6, Ex 39,
# Ey −40, l_oc 39, dc −0.08, r1 13, Θ 90°, N = 450. Expected: forced over the first degrees only,
# E1 0.00165 mm, rotation-checked e_peak −0.00210 mm (the paper's optimum: 0.11350 mm, and the
# envelope method on the paper's pins 0.08347 mm); outline radius 39 mm.
pulleygen: 1
name: envelope-optimal
joint:
  range_deg: 90
  pulley_radius: 13
  upper_pulley_radius: 15
pins:
  f: [-55, -6]
  e: [39, -40]
arc_bc:
  l_oc: 39
  dc: -0.08
solver:
  method: envelope
  steps: 450
