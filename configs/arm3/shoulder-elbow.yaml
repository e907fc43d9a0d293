# The elbow cable pair over the shoulder's 13 mm pulley: configs/envelope-optimal.yaml's design,
# the partner the mirror image of its pins (partner: {} takes it).
pulleygen: 1
name: shoulder-elbow
joint:
  range_deg: 90
  pulley_radius: 13
  upper_pulley_radius: 10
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
partner: {}
