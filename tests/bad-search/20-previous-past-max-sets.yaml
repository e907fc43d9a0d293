# `range: previous` with much finer steps: stage 1 has 8 sets and keeps them all, so stage 2
# spans fx −50..−40, l_oc 34..38 and dc −0.1..−0.05 at 0.01 mm, 0.01 mm and 0.001 mm/° steps:
# 1001 × 401 × 51 = 20 471 451 sets. Refused when stage 2 is planned, before it evaluates any,
# naming the stage, its grid's line, its size and the key.
# expect: line 35 column 13: search.stages[1].grid: stage 2 (narrow) has 20471451 parameter sets, more than search.max_sets = 200000
pulleygen: 1
name: previous-past-max-sets
joint:
  range_deg: 90
  pulley_radius: 13
  upper_pulley_radius: 15
pins:
  f: [-45, 2]
  e: {y: -20}
arc_bc:
  l_oc: 36
  dc: -0.09
solver:
  method: paper
  steps: 450
search:
  stages:
    - name: wide
      steps: 10
      grid:
        fx: {range: [-50, -40], step: 10}
        l_oc: {range: [34, 38], step: 4}
        dc: {range: [-0.1, -0.05], step: 0.05}
      filter: {satisfied: false}
      rank: e_max_eq21
      keep: all
    - name: narrow
      steps: 10
      grid:
        fx: {range: previous, step: 0.01}
        l_oc: {range: previous, step: 0.01}
        dc: {range: previous, step: 0.001}
      rank: e_max_eq21
      keep: all
