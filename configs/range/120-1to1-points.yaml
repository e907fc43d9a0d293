# Range frontier (docs/range.md, scripts/range_frontier.py): a 120 deg joint, 1:1 belt, Arc BC span 120 deg,
# point pins; outline radius <= 40 mm (l_oc <= 40, Ey >= -40).
pulleygen: 1
name: range-120-1to1-points
joint:
  range_deg: 120
  pulley_radius: 13
  upper_pulley_radius: 15
pins:
  f: [-55, -6]
  e: {y: -40}
arc_bc:
  l_oc: 39
  dc: -0.08
  span_deg: 120
solver:
  method: envelope
  steps: 450
search:
  stages:
    - name: wide
      steps: 90
      grid:
        fx: {range: [-100, -30], step: 10}
        fy: {range: [-40, 30], step: 5}
        ey: {range: [-40, -10], step: 10}
        l_oc: {range: [26, 40], step: 2}
        dc: {range: [-0.2, 0], step: 0.05}
      filter:
        satisfied: true
        params: {ey: {min: -40}, l_oc: {max: 40}}
      rank: e_peak
      keep: {best: 50}
    - name: narrow
      steps: 90
      grid:
        fx: {range: previous, step: 5}
        fy: {range: previous, step: 2.5}
        ey: {range: previous, step: 5}
        l_oc: {range: previous, step: 1}
        dc: {range: previous, step: 0.01}
      filter:
        satisfied: true
        params: {ey: {min: -40}, l_oc: {max: 40}}
      rank: e_peak
      keep: {best: 10}
    - name: fine
      steps: 450
      grid:
        fx: {range: previous, step: 5}
        fy: {range: previous, step: 2.5}
        ey: {range: previous, step: 5}
        l_oc: {range: previous, step: 1}
        dc: {range: previous, step: 0.01}
      filter:
        satisfied: true
        params: {ey: {min: -40}, l_oc: {max: 40}}
      rank: e_peak
      keep: all
