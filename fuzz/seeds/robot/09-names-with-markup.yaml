# A robot and a joint whose names hold a newline and markup; an absolute joint name.
# expect: 3 problems
# expect: line 7 column 8: robot = "arm\n<b>3</b>": expected 1 to 100 of [A-Za-z0-9._-]
# expect: line 10 column 12: joints[1].name = "el\nbow"
# expect: line 11 column 12: joints[2].name = "/abs/dir/sh"
pulleygen: 1
robot: "arm\n<b>3</b>"
joints:                      # base → tip
  - {name: shoulder, pulley_radius: 13, range_deg: 90}
  - {name: "el\nbow", pulley_radius: 10, range_deg: 90}
  - {name: "/abs/dir/sh", pulley_radius: 8,  range_deg: 90}
cables:                      # each drives one joint as a pair and passes every joint below
  - {drives: "el\nbow"}
  - {drives: "/abs/dir/sh"}
passings:                    # one pulley design per (joint passed, cable)
  - {joint: shoulder, cable: "el\nbow", spec: arm3/shoulder-elbow.yaml}
  - {joint: shoulder, cable: "/abs/dir/sh", spec: arm3/shoulder-wrist.yaml}
  - {joint: "el\nbow", cable: "/abs/dir/sh", spec: arm3/elbow-wrist.yaml}
shaft_clearance: 1           # mm between neighbouring parts on a shaft
