# Robust search (docs/method.md#robust-search): designs whose error stays small when built. Each
# set of the last stage is ranked by e_peak_p95, the p95 of |e_peak| over the design tolerances
# of `tolerances:` below (pins ±0.1 mm, outline ±0.1 mm, belt phase ±0.5°), by the one-at-a-time
# model the tolerance budget checks against its Monte Carlo. Envelope method with dc = 0 (Arc BC
# a circle about O, so p_E = l_OC and Arc AB the concentric arc of radius l_OC − r1: compensation
# that does not care where the pins are), pin F low so that its cable clears B.
# Outline radius ≤ 40 mm, |Ey| ≤ 40. Goal: design-source p95 ≤ 0.001 mm. Smaller pulleys do
# better (what is left is the E contact running past B when the belt's phase turns the pulley
# past Θ, which grows with l_OC); l_OC ≥ 20 keeps Arc AB's radius l_OC − r1 ≥ 7 mm, room for the
# 5 mm bore, its set screw and the GT2 hub beside the groove.
pulleygen: 1
name: robust-search
joint:
  range_deg: 90
  pulley_radius: 13           # r1 (not searched)
  upper_pulley_radius: 15
pins:
  f: [-40, -20]
  e: {y: -30}                 # Ex = l_oc of each set
arc_bc:
  l_oc: 35
  dc: 0
solver:
  method: envelope
  steps: 450
  margin_deg: 1              # Arc AB synthesised 1° past both ends: a belt phase error keeps
                              # the F contact on it
tolerances: {pins: 0.1, outline: 0.1, phase_deg: 0.5}
search:
  stages:
    # Pins and l_OC at N = 90, each set ranked by what it becomes when built.
    - name: wide
      steps: 90
      grid:
        fx: {range: [-70, -30], step: 5}
        fy: {range: [-70, -10], step: 5}
        ey: {range: [-40, -10], step: 10}
        l_oc: {range: [20, 40], step: 2}
        dc: 0
      filter:
        satisfied: true
        params: {ey: {min: -40}, l_oc: {max: 40}}
      rank: e_peak_p95
      keep: {best: 20}
    # The 20 best sets' ranges at N = 450, finer pins.
    - name: fine
      steps: 450
      grid:
        fx: {range: previous, step: 2.5}
        fy: {range: previous, step: 2.5}
        ey: {range: previous, step: 10}
        l_oc: {range: previous, step: 1}
        dc: 0
      filter:
        satisfied: true
        params: {ey: {min: -40}, l_oc: {max: 40}}
      rank: e_peak_p95
      keep: all
