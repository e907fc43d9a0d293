# Range frontier (docs/range.md, scripts/range_frontier.py): a 100 deg joint, 1:1 belt, Arc BC span 100 deg,
# 3 mm posts; outline radius <= 40 mm (l_oc <= 40, Ey >= -40).
pulleygen: 1
name: range-100-1to1-posts
joint:
  range_deg: 100
  pulley_radius: 13
  upper_pulley_radius: 15
pins:
  f: {at: [-55, -6], diameter: 3, wrap: ccw, travel_deg: 0}
  e: {y: -40, diameter: 3, wrap: cw, travel_deg: -90}
arc_bc:
  l_oc: 39
  dc: -0.08
  span_deg: 100
solver:
  method: envelope
  steps: 450
part:
  cable: {diameter: 1}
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
