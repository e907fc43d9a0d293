# expect: law.target.table
# expect: rows from 0° to 90°
# expect: rows that cover the range
pulleygen: 1
name: bad
law:
  topology: spool
  range_deg: 120
  target:
    table: [[0, 100], [45, 200], [90, 300]]
  spring: {stiffness_n_per_mm: 0.5, preload_n: 10}
  guide: {at: [0, 50]}
  core_radius: 8
