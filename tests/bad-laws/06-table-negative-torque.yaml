# expect: law.target.table[1]
# expect: a torque above 0 N·mm
pulleygen: 1
name: bad
law:
  topology: spool
  range_deg: 120
  target:
    table: [[0, 100], [60, -20], [120, 300]]
  spring: {stiffness_n_per_mm: 0.5, preload_n: 10}
  guide: {at: [0, 50]}
  core_radius: 8
