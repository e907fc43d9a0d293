# The wrist cable pair over the elbow's 10 mm pulley: configs/envelope-optimal.yaml's layout scaled
# by 10/13 (every length, r1 and dc; the error scales with them), rounded.
pulleygen: 1
name: elbow-wrist
joint:
  range_deg: 90
  pulley_radius: 10
  upper_pulley_radius: 8
pins:
  f: [-35, -12]
  e: {y: -31}             # x = arc_bc.l_oc
arc_bc:
  l_oc: 27
  dc: -0.023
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
partner: {}
