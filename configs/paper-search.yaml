# The staged search of the reference paper (section 3.1, Tables 1–3): docs/method.md#staged-search.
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
  e: {y: -20}                 # Ex = l_oc of each set (docs/method.md#frames-and-symbols)
arc_bc:
  l_oc: 36
  dc: -0.09
solver:
  method: paper
  steps: 450
  first_convexity_point: arc2
  unsolvable: clamp
search:
  stages:
    # Table 1. The paper prints Ey [−40, 10]; its total of 27 720 only fits −10.
    - name: wide
      steps: 90
      grid:
        fy: {range: [0, 10], step: 2}
        fx: {range: [-100, -45], step: 5}
        ey: {range: [-40, -10], step: 5}
        l_oc: {range: [20, 40], step: 2}
        dc: {range: [-0.2, 0], step: 0.05}
      filter:
        satisfied: true
        abs_below: {e_max_eq21: 0.1}
        params: {ey: {min: -30}}   # compact link
      rank: e_max_eq21
      keep: all
    # Table 2: stage 1's ranges, finer steps; the 50 best by |e_max_eq21| pass on.
    - name: narrow
      steps: 90
      grid:
        fy: {range: previous, step: 1}
        fx: {range: previous, step: 5}
        ey: {range: previous, step: 5}
        l_oc: {range: previous, step: 0.5}
        dc: {range: previous, step: 0.01}
      filter:
        satisfied: true
      rank: e_max_eq21
      keep: {best: 50}
    # Table 3: stage 2's ranges at N = 450; the first by |e_peak| is the optimum.
    - name: fine
      steps: 450
      grid:
        fy: {range: previous, step: 1}
        fx: {range: previous, step: 5}
        ey: {range: previous, step: 5}
        l_oc: {range: previous, step: 0.5}
        dc: {range: previous, step: 0.01}
      filter:
        satisfied: true
      rank: e_peak
      keep: all
  # Past the grid: Nelder–Mead from the 4 best sets of the last stage, inside its ranges.
  refine:
    starts: 4
    max_evaluations: 600
  # |e_peak| against size over stage 1's satisfied sets with Ey ≥ −30, solved at N = 450.
  pareto:
    stage: 1
    steps: 450
