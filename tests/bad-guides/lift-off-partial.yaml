# Lift-off over part of the range: configs/posts-optimal.yaml with guide E wrapped ccw. The cable
# wraps E that way up to about 43°, then its wrap would turn negative: it lifts off there, so the
# guide is to move (or be wrapped the other way), not wrapped on the wrong side everywhere.
# expect: error [rotation] the cable lifts off guide E from 42.920° to 90.000°
# expect: pins.e.wrap
# absent: wrapped on the wrong side
pulleygen: 1
name: posts-optimal
joint:
  range_deg: 90
  pulley_radius: 13           # r1, the joint pulley's cable-centreline radius
  upper_pulley_radius: 15
pins:
  f: {at: [-40, -16], diameter: 3, wrap: ccw, travel_deg: 0}    # cable arrives travelling +x
  e: {y: -40, diameter: 3, wrap: ccw, travel_deg: -90}         # x = l_oc; cable leaves travelling −y
arc_bc:
  l_oc: 30
  dc: -0.05
solver:
  method: envelope
  steps: 450
part:
  cable: {diameter: 1}
