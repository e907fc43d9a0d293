# Two parts on the shoulder's shaft overlap (exit 1).
# expect: line 15 column 13
# expect: on the shoulder shaft, shoulder-wrist (from z = 20.000 mm) overlaps shoulder-elbow (to 30.276 mm) and the 1.000 mm clearance by 11.276 mm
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
  - {joint: shoulder, cable: elbow, spec: arm/shoulder-elbow.yaml}
  - {joint: shoulder, cable: wrist, spec: arm/shoulder-wrist.yaml, z: 20}
  - {joint: elbow,    cable: wrist, spec: arm/elbow-wrist.yaml}
shaft_clearance: 1           # mm between neighbouring parts on a shaft
