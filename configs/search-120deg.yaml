# A staged search for a 120° joint with a 10 mm joint pulley, built like the paper's
# (configs/paper-search.yaml) but smaller. For a joint range other than 90° the paper is silent;
# pulleygen keeps Arc BC over β ∈ [0°, 90°] of the body frame (docs/method.md#arc-bc), so Arc
# AB covers the remaining turn, and N is the number of steps over the whole 120°.
pulleygen: 1
name: search-120deg
joint:
  range_deg: 120
  pulley_radius: 10           # r1
  upper_pulley_radius: 15
pins:
  f: [-45, 2]
  e: {y: -30}                 # Ex = l_oc of each set
arc_bc:
  l_oc: 30
  dc: -0.05
solver:
  method: paper
  steps: 480
search:
  stages:
    - name: wide
      steps: 120
      grid:
        fy: {range: [0, 8], step: 4}
        fx: {range: [-90, -45], step: 15}
        ey: {range: [-40, -20], step: 5}
        l_oc: {range: [24, 40], step: 4}
        dc: {range: [-0.15, 0.05], step: 0.05}
      filter:
        satisfied: true
        abs_below: {e_peak: 1.0}
      rank: e_peak
      keep: {best: 20}
    - name: narrow
      steps: 120
      grid:
        fy: {range: previous, step: 2}
        fx: {range: previous, step: 5}
        ey: {range: previous, step: 2.5}
        l_oc: {range: previous, step: 1}
        dc: {range: previous, step: 0.01}
      rank: e_peak
      keep: {best: 10}
    - name: fine
      steps: 480
      grid:
        fy: {range: previous, step: 1}
        fx: {range: previous, step: 5}
        ey: {range: previous, step: 2.5}
        l_oc: {range: previous, step: 0.5}
        dc: {range: previous, step: 0.01}
      rank: e_peak
      keep: all
  refine:
    starts: 2
    max_evaluations: 300
  pareto:
    stage: 1
    steps: 120
