# A joint whose name would climb out of the output folder (its passing folder and shaft STL are
# named after it).
# expect: joints[0].name
# expect: line 10 column 12
# expect: "../../escape/sh"
# expect: expected 1 to 100 of [A-Za-z0-9._-], not starting with '.' (it names the passing folders
pulleygen: 1
robot: arm3
joints:                      # base → tip
  - {name: "../../escape/sh", pulley_radius: 13, range_deg: 90}
  - {name: elbow,    pulley_radius: 10, range_deg: 90}
  - {name: wrist,    pulley_radius: 8,  range_deg: 90}
cables:                      # each drives one joint as a pair and passes every joint below
  - {drives: elbow}
  - {drives: wrist}
passings:                    # one pulley design per (joint passed, cable)
  - {joint: "../../escape/sh", cable: elbow, spec: arm/shoulder-elbow.yaml}
  - {joint: "../../escape/sh", cable: wrist, spec: arm/shoulder-wrist.yaml}
  - {joint: elbow,    cable: wrist, spec: arm/elbow-wrist.yaml}
shaft_clearance: 1           # mm between neighbouring parts on a shaft
