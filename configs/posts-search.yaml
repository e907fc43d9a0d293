# Search for real guide posts: the envelope method designs Arc AB for 3 mm posts at F and E
# (cable centreline wrap radius (3 + 1)/2 = 2 mm), routed as a robot would: the cable arrives at
# F travelling +x and turns counter-clockwise round it, turns clockwise round E and leaves
# travelling −y. Each set's centres move with the grid; diameter, wrap and travel stay. A set
# whose cable lifts off a post, or whose posts come closer to the turning pulley than post
# radius + cable radius + clearance, fails validation and is dropped. Goal: rotation-checked
# |e_peak| ≤ 0.002 mm at N = 450 with an outline radius ≤ 40 mm and |Ey| ≤ 40 mm; its winner is
# configs/posts-optimal.yaml.
pulleygen: 1
name: posts-search
joint:
  range_deg: 90
  pulley_radius: 13           # r1 (not searched)
  upper_pulley_radius: 15
pins:
  f: {at: [-55, -6], diameter: 3, wrap: ccw, travel_deg: 0}    # a 3 mm post; the cable arrives travelling +x
  e: {y: -40, diameter: 3, wrap: cw, travel_deg: -90}          # a 3 mm post below C; the cable leaves travelling −y
arc_bc:
  l_oc: 39
  dc: -0.08
solver:
  method: envelope
  steps: 450
part:
  cable: {diameter: 1}        # 1 mm cable: its centreline wraps each post at (3 + 1)/2 = 2 mm
search:
  stages:
    # Past the paper's Table 1: Fy below 0, Fx from −100 to −40, l_oc 30..40, dc −0.2..0.
    - name: wide
      steps: 90
      grid:
        fx: {range: [-100, -40], step: 5}
        fy: {range: [-20, 10], step: 2}
        ey: {range: [-40, -10], step: 10}
        l_oc: {range: [30, 40], step: 2}
        dc: {range: [-0.2, 0], step: 0.05}
      filter:
        satisfied: true
        params: {ey: {min: -40}, l_oc: {max: 40}}   # part no larger than the paper's
      rank: e_peak
      keep: {best: 50}
    # The 50 best sets' ranges, finer steps.
    - name: narrow
      steps: 90
      grid:
        fx: {range: previous, step: 5}
        fy: {range: previous, step: 2}
        ey: {range: previous, step: 5}
        l_oc: {range: previous, step: 1}
        dc: {range: previous, step: 0.01}
      filter:
        satisfied: true
        params: {ey: {min: -40}, l_oc: {max: 40}}
      rank: e_peak
      keep: {best: 20}
    # N = 450 over the 20 best sets' ranges; the first by |e_peak| is the optimum.
    - name: fine
      steps: 450
      grid:
        fx: {range: previous, step: 5}
        fy: {range: previous, step: 2}
        ey: {range: previous, step: 5}
        l_oc: {range: previous, step: 1}
        dc: {range: previous, step: 0.01}
      filter:
        satisfied: true
        params: {ey: {min: -40}, l_oc: {max: 40}}
      rank: e_peak
      keep: all
