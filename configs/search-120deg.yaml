# A staged search for a 120° joint with a 10 mm joint pulley and an outline of at most 30 mm
# (l_oc ≤ 30, Ey ≥ −30). The paper's method has no Arc BC beyond 90°, and its outlines for this
# range turn concave (a search on it finds nothing that can be made); the envelope method with
# an Arc BC span as wide as the range compensates the joint (docs/range.md). N counts steps over
# the whole 120°.
pulleygen: 1
name: search-120deg
joint:
  range_deg: 120
  pulley_radius: 10           # r1
  upper_pulley_radius: 15
pins:
  f: [-45, -10]
  e: {y: -25}                 # Ex = l_oc of each set
arc_bc:
  l_oc: 26
  dc: -0.05
  span_deg: 120
solver:
  method: envelope
  steps: 480
search:
  stages:
    - name: wide
      steps: 120
      grid:
        fx: {range: [-80, -30], step: 10}
        fy: {range: [-50, 0], step: 10}
        ey: {range: [-30, -10], step: 5}
        l_oc: {range: [20, 30], step: 2}
        dc: {range: [-0.15, 0], step: 0.05}
      filter:
        satisfied: true
        params: {ey: {min: -30}, l_oc: {max: 30}}
      rank: e_peak
      keep: {best: 20}
    - name: narrow
      steps: 120
      grid:
        fx: {range: previous, step: 5}
        fy: {range: previous, step: 5}
        ey: {range: previous, step: 2.5}
        l_oc: {range: previous, step: 1}
        dc: {range: previous, step: 0.025}
      filter:
        satisfied: true
        params: {ey: {min: -30}, l_oc: {max: 30}}
      rank: e_peak
      keep: {best: 10}
    - name: fine
      steps: 480
      grid:
        fx: {range: previous, step: 5}
        fy: {range: previous, step: 5}
        ey: {range: previous, step: 2.5}
        l_oc: {range: previous, step: 1}
        dc: {range: previous, step: 0.025}
      filter:
        satisfied: true
        params: {ey: {min: -30}, l_oc: {max: 30}}
      rank: e_peak
      keep: all
  refine:
    starts: 2
    max_evaluations: 300
  pareto:
    stage: 1
    steps: 120
