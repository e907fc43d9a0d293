# Wrong side, designed for: configs/range/120-1to1-posts.yaml's base design (the envelope method
# designs Arc AB for its posts) with guide F wrapped cw instead of ccw. The cable arrives at F
# travelling +x and must turn counter-clockwise round it to reach the pulley; wrapped cw it lifts
# off at every angle, and the outline laid with the cable on the wrong side of F touches Arc BC
# on the F side: that contact error follows from the wrong wrap and is not listed.
# expect: error [guides] guide F is wrapped on the wrong side (pins.f.wrap: cw)
# expect: write pins.f.wrap: ccw, or a pins.f.travel_deg the cable turns clockwise onto
# expect: findings that follow from the guides error (contact, corners)
# absent: [contact]
# absent: lifts off guide F from
pulleygen: 1
name: range-120-1to1-posts
joint:
  range_deg: 120
  pulley_radius: 13
  upper_pulley_radius: 15
pins:
  f: {at: [-55, -6], diameter: 3, wrap: cw, travel_deg: 0}
  e: {y: -40, diameter: 3, wrap: cw, travel_deg: -90}
arc_bc:
  l_oc: 39
  dc: -0.08
  span_deg: 120
solver:
  method: envelope
  steps: 450
part:
  cable: {diameter: 1}
