# expect: law.topology
# expect: not available in this build
pulleygen: 1
name: bad
law:
  topology: through
  range_deg: 120
  target:
    gravity: {mass_kg: 0.5, arm_mm: 150, at_deg: 30}
  spring: {stiffness_n_per_mm: 0.5, preload_n: 10}
  guide: {at: [0, 50]}
  core_radius: 8
