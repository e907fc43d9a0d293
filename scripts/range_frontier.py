#!/usr/bin/env python3
"""The range frontier (docs/range.md): for joint ranges 90, 100, ... 180 degrees, the best true
e_peak the staged envelope search finds with the two range levers free (the Arc BC span with a
1:1 belt, and a belt ratio with a 40-tooth hub), outline radius <= 40 mm, for point pins and for
3 mm posts.

    scripts/range_frontier.py [--write-specs] [--bin target/release/pulleygen]

--write-specs (re)writes the search specs under configs/range/ from the template below; without
it the committed specs are run as they are. Every search runs `pulleygen optimize`, its winner
(best.yaml) is checked with `pulleygen check --json`, and the table (docs/range-table.md, included
in docs/range.md by hand) and the plot (docs/range.png) are written from those reports only.
"""
import argparse
import json
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
RANGES = list(range(90, 181, 10))
HUB_TEETH = 40
MAX_A_DEG = 270.0  # A (span + pulley turn) must come before D (the loader's rule)

PINS = {
    "points": ("  f: [-55, -6]\n  e: {y: -40}\n", ""),
    "posts": (
        "  f: {at: [-55, -6], diameter: 3, wrap: ccw, travel_deg: 0}\n"
        "  e: {y: -40, diameter: 3, wrap: cw, travel_deg: -90}\n",
        "  cable: {diameter: 1}\n",
    ),
}

STAGE = """    - name: {name}
      steps: {steps}
      grid:
        fx: {fx}
        fy: {fy}
        ey: {ey}
        l_oc: {l_oc}
        dc: {dc}
      filter:
        satisfied: true
        params: {{ey: {{min: -40}}, l_oc: {{max: 40}}}}
      rank: e_peak
      keep: {keep}
"""


def stages():
    wide = dict(name="wide", steps=90, fx="{range: [-100, -30], step: 10}",
                fy="{range: [-40, 30], step: 5}", ey="{range: [-40, -10], step: 10}",
                l_oc="{range: [26, 40], step: 2}", dc="{range: [-0.2, 0], step: 0.05}",
                keep="{best: 50}")
    narrow = dict(name="narrow", steps=90, fx="{range: previous, step: 5}",
                  fy="{range: previous, step: 2.5}", ey="{range: previous, step: 5}",
                  l_oc="{range: previous, step: 1}", dc="{range: previous, step: 0.01}",
                  keep="{best: 10}")
    fine = dict(narrow, name="fine", steps=450, keep="all")
    return "".join(STAGE.format(**s) for s in (wide, narrow, fine))


def variants(theta):
    """(lever name, span_deg, joint_teeth or None) for a range theta."""
    out = []
    # 1:1 belt, span as wide as the range while A stays before D.
    span = min(float(theta), 150.0, MAX_A_DEG - theta - 5.0)
    if span >= 30.0:
        out.append(("1to1", span, None))
    # A belt that brings the pulley's turn to about 90 degrees (a 40-tooth hub).
    teeth = round(HUB_TEETH * 90.0 / theta)
    if teeth != HUB_TEETH:
        out.append(("belt", 90.0, teeth))
    return out


def spec_text(theta, lever, span, teeth, pins):
    name = f"range-{theta}-{lever}-{pins}"
    f_e, part = PINS[pins]
    belt = f"  belt: {{joint_teeth: {teeth}}}\n" if teeth else ""
    hub = f"  hub: {{teeth: {HUB_TEETH}}}\n" if teeth else ""
    part_section = f"part:\n{part}{hub}" if (part or hub) else ""
    lever_text = (f"belt {teeth}:{HUB_TEETH} (k = {teeth / HUB_TEETH:g}), Arc BC span {span:g} deg"
                  if teeth else f"1:1 belt, Arc BC span {span:g} deg")
    return (
        f"# Range frontier (docs/range.md, scripts/range_frontier.py): a {theta} deg joint, "
        f"{lever_text},\n# {pins.replace('points', 'point pins').replace('posts', '3 mm posts')}; "
        "outline radius <= 40 mm (l_oc <= 40, Ey >= -40).\n"
        f"pulleygen: 1\nname: {name}\njoint:\n  range_deg: {theta}\n  pulley_radius: 13\n"
        f"  upper_pulley_radius: 15\n{belt}pins:\n{f_e}arc_bc:\n  l_oc: 39\n  dc: -0.08\n"
        f"  span_deg: {span:g}\nsolver:\n  method: envelope\n  steps: 450\n{part_section}"
        f"search:\n  stages:\n{stages()}"
    )


def run(cmd):
    return subprocess.run(cmd, cwd=ROOT, check=False, capture_output=True, text=True)


def outline_radius(report):
    return max((x * x + y * y) ** 0.5 for x, y in report["outline"])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--write-specs", action="store_true")
    ap.add_argument("--bin", default="target/release/pulleygen")
    ap.add_argument("--replot", action="store_true",
                    help="redo the table and plot from target/range/frontier.json only")
    args = ap.parse_args()
    if args.replot:
        rows = json.loads((ROOT / "target" / "range" / "frontier.json").read_text())
        write_table(rows)
        write_plot(rows)
        return
    spec_dir = ROOT / "configs" / "range"
    out_dir = ROOT / "target" / "range"
    if args.write_specs:
        spec_dir.mkdir(parents=True, exist_ok=True)
        for theta in RANGES:
            for lever, span, teeth in variants(theta):
                for pins in PINS:
                    path = spec_dir / f"{theta}-{lever}-{pins}.yaml"
                    path.write_text(spec_text(theta, lever, span, teeth, pins))
    rows = []
    for spec in sorted(spec_dir.glob("*.yaml"), key=lambda p: (int(p.stem.split("-")[0]), p.stem)):
        theta_s, lever, pins = spec.stem.split("-")
        opt = run([args.bin, "optimize", str(spec.relative_to(ROOT)), "-o", str(out_dir)])
        name = f"range-{spec.stem}"
        best = out_dir / name / "best.yaml"
        row = dict(theta=int(theta_s), lever=lever, pins=pins, spec=str(spec.relative_to(ROOT)))
        if opt.returncode != 0 or not best.exists():
            row.update(e_peak=None, note=(opt.stderr.strip().splitlines() or ["no winner"])[-1])
        else:
            chk = run([args.bin, "check", "--json", str(best.relative_to(ROOT))])
            rep = json.loads(chk.stdout)
            joint = rep["spec"].get("joint") or {}
            errors = [f for f in rep["validation"]["findings"] if f["severity"] == "error"]
            row.update(
                e_peak=rep["e_peak"],
                valid=chk.returncode == 0 and not errors,
                radius=outline_radius(rep),
                span=joint.get("arc_bc_span_deg", 90.0),
                ratio=joint.get("belt_ratio", 1.0),
                teeth=(joint.get("joint_teeth"), joint.get("hub_teeth")),
                p95_design=rep["tolerance"]["monte_carlo"]["design"]["p95"],
                note="" if not errors else errors[0]["message"][:90],
            )
        rows.append(row)
        print(f"{spec.stem}: e_peak {row.get('e_peak')}", file=sys.stderr)
    (ROOT / "target" / "range" / "frontier.json").write_text(json.dumps(rows, indent=1))
    write_table(rows)
    write_plot(rows)


def cell(r):
    if r.get("e_peak") is None:
        return "no set that can be made"
    flag = " mm" if r["valid"] else " mm, fails validation"
    return f"{r['e_peak']:+.6f}{flag}"


def write_table(rows):
    lines = [
        "| Θ | pins | 1:1 belt, span = min(Θ, 150°, 265° − Θ) | belt to a ≈ 90° pulley turn (40-tooth hub) | best |",
        "|---|---|---|---|---|",
    ]
    for theta in RANGES:
        for pins in PINS:
            rs = [r for r in rows if r["theta"] == theta and r["pins"] == pins]
            one = next((r for r in rs if r["lever"] == "1to1"), None)
            belt = next((r for r in rs if r["lever"] == "belt"), None)
            ok = [r for r in rs if r.get("e_peak") is not None and r["valid"]]
            best = min(ok, key=lambda r: abs(r["e_peak"]), default=None)

            def desc(r):
                if r is None:
                    return "—"
                text = cell(r)
                if r.get("e_peak") is None:
                    return text
                if r["lever"] == "belt":
                    return f"{text}, {r['teeth'][0]}:{r['teeth'][1]} (k = {r['ratio']:g})"
                return f"{text}, span {r['span']:g}°"

            best_text = (f"**{abs(best['e_peak']):.6f} mm** ([{best['spec']}](../{best['spec']}))"
                         if best else "none valid")
            lines.append(f"| {theta}° | {pins} | {desc(one)} | {desc(belt)} | {best_text} |")
    (ROOT / "docs" / "range-table.md").write_text("\n".join(lines) + "\n")


def write_plot(rows):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 4.5), dpi=120)
    styles = {("1to1", "points"): ("C0", "o", "1:1, span free, point pins"),
              ("1to1", "posts"): ("C0", "s", "1:1, span free, 3 mm posts"),
              ("belt", "points"): ("C3", "o", "belt ratio, point pins"),
              ("belt", "posts"): ("C3", "s", "belt ratio, 3 mm posts")}
    for (lever, pins), (colour, marker, label) in styles.items():
        # Only winners that validate: a part that cannot be made is no point on the frontier.
        pts = [(r["theta"], abs(r["e_peak"])) for r in rows
               if r["lever"] == lever and r["pins"] == pins and r.get("e_peak") is not None
               and r["valid"]]
        if pts:
            xs, ys = zip(*pts)
            ax.semilogy(xs, [max(y, 1e-7) for y in ys], marker=marker, color=colour, label=label,
                        linestyle="-" if pins == "points" else "--")
    ax.axhline(0.01, color="k", linewidth=0.8, linestyle=":")
    ax.text(91, 0.012, "goal 0.01 mm", fontsize=8)
    ax.set_xlabel("joint range Θ (°)")
    ax.set_ylabel("best true |e_peak| (mm)")
    ax.set_title("Range frontier: envelope search, outline radius ≤ 40 mm")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(ROOT / "docs" / "range.png")


if __name__ == "__main__":
    main()
