# A spool pulley that balances a 0.5 kg link whose centre of mass is 150 mm from the joint,
# 30° past the vertical at θ = 0, over 120° of travel, with an extension spring of 0.5 N/mm and
# 10 N preload led over an eyelet S 50 mm above the axis. docs/laws.md explains every key.
pulleygen: 1
name: gravity-arm
law:
  topology: spool
  range_deg: 120            # the pulley's turn Θ (up to 300°)
  target:
    gravity: {mass_kg: 0.5, arm_mm: 150, at_deg: 30}   # τ* = m·g·a·sin(θ + 30°)
  spring: {stiffness_n_per_mm: 0.5, preload_n: 10}
  guide: {at: [0, 50]}      # S, an eyelet: the cable's centre line passes through it
  core_radius: 8            # the outline keeps this disc round the shaft (mm)
  steps: 360
  anchor: {hole_diameter: 2.5}   # the cable-end hole for a crimped stop (default 2.5 × cable)
part:                       # the pulley spec's part keys; the hub is plain: it sits on the joint's shaft
  bore: {diameter: 6, d_flat: 0.5}
  hub: {kind: plain, outside_diameter: 16, width: 8, set_screw: 3}
