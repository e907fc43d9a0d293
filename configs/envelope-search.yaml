# Search for the envelope method (docs/method.md#envelope-method): the paper's ranges and beyond
# (F below the x axis, E down to −40, l_oc up to 40, steeper and flatter Arc BC), ranked by
# |e_peak|. Goal: |e_peak| ≤ 0.01 mm at N = 450 with an outline no larger than the paper's
# (radius ≤ 40 mm, |Ey| ≤ 40). r1 stays the robot's 13 mm; Ex = l_oc (E straight below C).
#
# The envelope's e_peak must be the rotation-checked one (its design law alone does not see the
# lines the half-plane intersection cuts away, nor F-side contact on Arc BC): the search must
# solve, close and validate each envelope set, drop those that fail validation and rank by the
# rotation check. Its winner is configs/envelope-optimal.yaml: Fx −45, Fy −16, l_oc 35,
# dc −0.03, e_peak −0.000176 mm at N = 450, E1 0.000011 mm, radius 35 mm.
pulleygen: 1
name: envelope-search
joint:
  range_deg: 90
  pulley_radius: 13           # r1 (not searched)
  upper_pulley_radius: 15
pins:
  f: [-55, -6]
  e: {y: -40}                 # Ex = l_oc of each set
arc_bc:
  l_oc: 39
  dc: -0.08
solver:
  method: envelope
  steps: 450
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
      keep: {best: 100}
    # The 100 best sets' ranges, finer steps; Ey stays on the 10 mm grid (12 960 sets instead
    # of 22 680 with 5 mm steps, and the same winner).
    - name: narrow
      steps: 90
      grid:
        fx: {range: previous, step: 5}
        fy: {range: previous, step: 2}
        ey: {range: previous, step: 10}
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
