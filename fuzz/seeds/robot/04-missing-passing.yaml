# The wrist pair passes the elbow, but no passing designs it.
# expect: cables[1]
# expect: line 14 column 14
# expect: wrist passes elbow with no passing
# expect: add {joint: elbow, cable: wrist
pulleygen: 1
robot: arm3
joints:                      # base → tip
  - {name: shoulder, pulley_radius: 13, range_deg: 90}
  - {name: elbow,    pulley_radius: 10, range_deg: 90}
  - {name: wrist,    pulley_radius: 8,  range_deg: 90}
cables:                      # each drives one joint as a pair and passes every joint below
  - {drives: elbow}
  - {drives: wrist}
passings:                    # one pulley design per (joint passed, cable)
  - {joint: shoulder, cable: elbow, spec: arm3/shoulder-elbow.yaml}
  - {joint: shoulder, cable: wrist, spec: arm3/shoulder-wrist.yaml}
shaft_clearance: 1           # mm between neighbouring parts on a shaft
