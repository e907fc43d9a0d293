# expect: part.cable.diameter
# expect: the cable's diameter is law.cable_diameter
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
  cable: {diameter: 2}
