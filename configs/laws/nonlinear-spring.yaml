# A nonlinear rotational spring: a stiffening torque–angle table (50 N·mm at rest to 1150 N·mm
# at 90°, a series-elastic joint's progressive spring) from a linear extension spring of 2 N/mm
# with 5 N preload over an eyelet S. The table is interpolated by the monotone cubic (PCHIP),
# which never overshoots between rows. docs/laws.md explains every key.
pulleygen: 1
name: nonlinear-spring
law:
  topology: spool
  range_deg: 90
  target:
    table:                  # [angle_deg, torque_nmm], angles increasing, covering 0 to 90°
      - [0, 50]
      - [15, 120]
      - [30, 220]
      - [45, 360]
      - [60, 560]
      - [75, 820]
      - [90, 1150]
  spring: {stiffness_n_per_mm: 2, preload_n: 5}
  guide: {at: [0, 60]}
  core_radius: 4
  steps: 360
part:                       # a plain hub on the joint's 5 mm D-shaft, small enough to clear the anchor hole
  hub: {kind: plain, outside_diameter: 9, width: 6, set_screw: 3}
