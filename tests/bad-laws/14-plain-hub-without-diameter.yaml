# expect: part.hub.outside_diameter
# expect: the plain hub's diameter (mm)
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
  hub: {kind: plain, width: 8}
