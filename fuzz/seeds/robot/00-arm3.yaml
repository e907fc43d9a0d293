# A three-joint cable-driven arm: the elbow and the wrist are each driven by a cable pair; the
# elbow pair passes the shoulder, the wrist pair the shoulder and the elbow. One pulley pair per
# passing (configs/arm3/), the wrist's over the shoulder found by a small search.
# `pulleygen robot configs/robot-arm3.yaml` builds out/arm3/.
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
  - {joint: elbow,    cable: wrist, spec: arm3/elbow-wrist.yaml}
shaft_clearance: 1           # mm between neighbouring parts on a shaft
