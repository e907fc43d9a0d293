# expect: law.anchor.hole_diameter
# expect: a diameter in (0, 50] mm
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
  anchor: {hole_diameter: 0}
