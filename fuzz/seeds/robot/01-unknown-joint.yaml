# A passing names a joint the robot does not have.
# expect: passings[2].joint
# expect: line 18 column 13
# expect: knee
# expect: one of the joints: shoulder, elbow, wrist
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
  - {joint: knee,     cable: wrist, spec: arm3/elbow-wrist.yaml}
shaft_clearance: 1           # mm between neighbouring parts on a shaft
