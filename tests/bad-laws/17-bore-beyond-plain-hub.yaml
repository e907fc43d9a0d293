# expect: part.bore.diameter
# expect: plain hub's diameter 10.000 mm
pulleygen: 1
name: bad
law:
  topology: spool
  range_deg: 120
  target:
    gravity: {mass_kg: 0.5, arm_mm: 150, at_deg: 30}
  spring: {stiffness_n_per_mm: 0.5, preload_n: 10}
  guide: {at: [0, 50]}
  core_radius: 8
part:
  bore: {diameter: 8}
  hub: {kind: plain, outside_diameter: 10}
