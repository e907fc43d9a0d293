# The paper's optimum prepared for laser cutting from 1.5 mm and 2 mm sheet: kerf compensated
# (0.15 mm beam width), round 5 mm bore for a press-fit shaft, no set screw.
pulleygen: 1
name: laser-kerf
joint:
  range_deg: 90
  pulley_radius: 13
pins:
  f: [-45, 2]
  e: {y: -20}               # directly below C: x = arc_bc.l_oc
arc_bc:
  l_oc: 36
  dc: -0.09
solver:
  method: paper
  steps: 450
part:
  cable: {diameter: 1.0, min_bend_radius: 2.0}
  groove: {width: 1.5}
  flange: {height: 3.0, thickness: 2.0}
  bore: {diameter: 5.0, fit_clearance: 0.0, d_flat: null}
  hub: {teeth: 20, width: 6.0, set_screw: null}
  export: {chord_tolerance: 0.005, kerf: 0.15}
  round_corners: true     # cut the path a cable of bend radius 2 mm follows
