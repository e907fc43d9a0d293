# expect: law.target.table[2]
# expect: angle 30° after 40°
# expect: angles that increase from row to row
pulleygen: 1
name: bad
law:
  topology: spool
  range_deg: 120
  target:
    table: [[0, 100], [40, 200], [30, 300], [120, 400]]
  spring: {stiffness_n_per_mm: 0.5, preload_n: 10}
  guide: {at: [0, 50]}
  core_radius: 8
