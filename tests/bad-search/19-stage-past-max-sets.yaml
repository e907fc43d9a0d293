# A stage whose literal grid has 551 × 201 × 21 = 2 325 771 sets (fx and l_oc at 0.1 mm steps): refused at load,
# before any set is evaluated, naming the stage, its size and the key that allows more.
# expect: line 24 column 13: search.stages[0].grid = 2325771 sets: expected at most 200000 sets per stage (search.max_sets)
pulleygen: 1
name: past-max-sets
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
      steps: 90
      grid:
        fx: {range: [-100, -45], step: 0.1}
        l_oc: {range: [20, 40], step: 0.1}
        dc: {range: [-0.2, 0], step: 0.01}
      rank: e_max_eq21
      keep: all
