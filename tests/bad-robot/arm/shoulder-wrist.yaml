# The wrist cable pair over the shoulder's 13 mm pulley, found by a small search about
# configs/envelope-optimal.yaml's pins (9 sets at N = 450); the robot builds its best set with the
# partner the mirror image of its pins.
pulleygen: 1
name: shoulder-wrist
joint:
  range_deg: 90
  pulley_radius: 13
  upper_pulley_radius: 8
pins:
  f: [-45, -16]
  e: {y: -40}             # x = arc_bc.l_oc
arc_bc:
  l_oc: 35
  dc: -0.03
solver:
  method: envelope
  steps: 450
  first_convexity_point: arc2
  unsolvable: clamp
part:
  cable: {diameter: 1, min_bend_radius: 2}
  clearance: 0.3
  groove: {width: 1.5}
  flange: {height: 3, thickness: 2}
  bore: {diameter: 5, fit_clearance: 0.1, d_flat: 0.5}
  hub: {teeth: 20, width: 7, tooth_allowance: 0.2, set_screw: 3}
  export: {chord_tolerance: 0.005, kerf: 0}
search:
  stages:
    # Fx and Fy about configs/envelope-optimal.yaml's (−45, −16), l_oc and dc its own.
    - name: pins
      steps: 450
      grid:
        fx: {range: [-50, -40], step: 5}
        fy: {range: [-18, -14], step: 2}
        ey: -40
        l_oc: 35
        dc: -0.03
      filter:
        satisfied: true
      rank: e_peak
      keep: {best: 3}
