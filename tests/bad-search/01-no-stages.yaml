# The staged search of the reference paper (section 3.1, Tables 1–3), as docs/method.md states it.
# `pulleygen optimize configs/paper-search.yaml` reproduces: 27 720 / 32 175 / 8 640 sets;
# 13 874 satisfied in stage 1; the ranges of Tables 2 and 3; the optimum Fx −45, Fy 2, Ey −20,
# l_oc 36, dc −0.09 with e_peak 0.113497 mm at N = 450.
#
# The keys above `search:` are a complete pulley spec: the base design. A parameter that a
# stage's grid leaves out keeps its value here; pin E's x follows l_oc (`e: {y: …}`).
pulleygen: 1
name: paper-search
joint:
  range_deg: 90
  pulley_radius: 13           # r1 (not searched)
  upper_pulley_radius: 15
pins:
  f: [-45, 2]
  e: {y: -20}                 # Ex = l_oc of each set (docs/method.md, Frames and symbols)
arc_bc:
  l_oc: 36
  dc: -0.09
solver:
  method: paper
  steps: 450
  first_convexity_point: arc2
  unsolvable: clamp
search:
  stages: []
# expect: search.stages
