# A belt needs a GT2 hub: a plain hub has no teeth.
pulleygen: 1
name: envelope-optimal
joint:
  range_deg: 90
  pulley_radius: 13
  upper_pulley_radius: 15
  belt: {joint_teeth: 40}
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
  hub: {kind: plain, outside_diameter: 16, width: 7, set_screw: 3}
  export: {chord_tolerance: 0.005, kerf: 0}
# expect: joint.belt = a belt
# expect: no belt with a plain hub
