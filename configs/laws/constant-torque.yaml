# A spool pulley that gives 400 N·mm at every angle over 270° (a constant-torque spring motor)
# from an ordinary extension spring: 0.3 N/mm with 30 N preload, led over an eyelet S 60 mm
# from the axis. The moment arm falls from 13.3 to 8.9 mm as the spring stretches from 100 to
# 150 mm, so tension × arm stays 400 N·mm. docs/laws.md explains every key.
pulleygen: 1
name: constant-torque
law:
  topology: spool
  range_deg: 270
  target:
    constant: {torque_nmm: 400}
  spring: {stiffness_n_per_mm: 0.3, preload_n: 30}
  guide: {at: [0, 60]}
  core_radius: 5
  steps: 540
