# An Arc BC span grid with the paper's method.
pulleygen: 1
name: bad-p95
joint:
  range_deg: 90
  pulley_radius: 13           # r1 (not searched)
  upper_pulley_radius: 15
pins:
  f: [-55, -6]
  e: {y: -40}                 # Ex = l_oc of each set
arc_bc:
  l_oc: 39
  dc: -0.08
solver:
  method: paper
  steps: 450
search:
  stages:
    - name: robust
      steps: 450
      grid:
        fx: {range: [-45, -40], step: 5}
        fy: {range: [-2, 2], step: 2}
        ey: {range: [-40, -35], step: 5}
        l_oc: {range: [38, 39], step: 1}
        dc: -0.05
        span_deg: {range: [90, 110], step: 10}
      filter:
        satisfied: true
        abs_below: {e_peak_p95: 0.05}
      rank: e_peak
      keep: all
# expect: search.stages[0].grid.span_deg
# expect: 90 with method: paper
