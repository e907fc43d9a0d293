# A robust stage with a negative e_peak_p95 bound.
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
  method: envelope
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
      filter:
        satisfied: true
        abs_below: {e_peak_p95: -1}
      rank: e_peak_p95
      keep: all
# expect: search.stages[0].filter.abs_below.e_peak_p95 = -1
# expect: line 29 column 33
# expect: a positive bound in mm
