# A passing's spec predicts the coupling with another upper pulley than the driven joint's.
# expect: passings[0].spec
# expect: line 16 column 43
# expect: joint.upper_pulley_radius 15
# expect: the pulley radius of the joint elbow its cable drives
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
  - {joint: shoulder, cable: elbow, spec: arm3/shoulder-elbow-upper-15.yaml}
  - {joint: shoulder, cable: wrist, spec: arm3/shoulder-wrist.yaml}
  - {joint: elbow,    cable: wrist, spec: arm3/elbow-wrist.yaml}
shaft_clearance: 1           # mm between neighbouring parts on a shaft
