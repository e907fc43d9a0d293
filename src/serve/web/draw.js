// The two drawings: the profile view (outline turned by the joint angle, Arc AB and BC, the
// guides, pins F and E, the cable) and the error curves. Plain SVG, y up, lengths in mm.
"use strict";

const NS = "http://www.w3.org/2000/svg";

function el(name, attrs, parent) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

// Body frame → fixed frame at joint angle θ (degrees): the pulley turns clockwise.
function turn(p, deg) {
  const a = (-deg * Math.PI) / 180, c = Math.cos(a), s = Math.sin(a);
  return [c * p[0] - s * p[1], s * p[0] + c * p[1]];
}

const pts = (list) => list.map((p) => p[0].toFixed(4) + "," + p[1].toFixed(4)).join(" ");

const Profile = {
  // The view box (mm): fixed while the user drags so the picture does not jump.
  box: null,

  fit(report) {
    // A pair's partner groove and pins are drawn too, so they are in the box.
    const partner = report.partner ? report.partner.outline.concat([report.partner.pins.f, report.partner.pins.e]) : [];
    const all = report.outline.concat(report.pins.map((p) => p.centre), [[0, 0]], partner);
    let r = 0;
    for (const p of report.outline.concat(partner)) r = Math.max(r, Math.hypot(p[0], p[1]));
    const xs = all.map((p) => p[0]).concat([-r, r]), ys = all.map((p) => p[1]).concat([-r, r]);
    const pad = 8;
    const x0 = Math.min(...xs) - pad, x1 = Math.max(...xs) + pad;
    const y0 = Math.min(...ys) - pad, y1 = Math.max(...ys) + pad;
    this.box = [x0, y0, x1 - x0, y1 - y0];
  },

  // Redraws into `svg`; `pins` (world frame) may differ from the report's while dragging.
  draw(svg, report, view, deg, pins) {
    if (!this.box) this.fit(report);
    const [x0, y0, w, h] = this.box;
    svg.setAttribute("viewBox", `${x0} ${-(y0 + h)} ${w} ${h}`);
    svg.replaceChildren();
    const g = el("g", { transform: "scale(1,-1)", id: "world" }, svg);
    this.grid(g);
    el("polygon", { points: pts(report.outline.map((p) => turn(p, deg))), class: "outline" }, g);
    this.partner(g, report, deg);
    el("polyline", { points: pts(report.arc_ab.map((p) => turn(p, deg))), class: "arc-ab" }, g);
    el("polyline", { points: pts(report.arc_bc.map((p) => turn(p, deg))), class: "arc-bc" }, g);
    el("circle", { cx: 0, cy: 0, r: 0.8, class: "origin" }, g);
    for (const gv of view.guides) {
      if (gv) el("circle", { cx: gv.centre[0], cy: gv.centre[1], r: gv.radius, class: "guide" }, g);
    }
    this.cable(g, view, deg);
    for (const [i, name] of ["f", "e"].entries()) {
      const c = pins ? pins[i] : report.pins[i].centre;
      const pin = el("circle", { cx: c[0], cy: c[1], r: 2.2, class: "pin", id: "pin-" + name, "data-pin": name }, g);
      pin.appendChild(document.createElementNS(NS, "title")).textContent = `pin ${name.toUpperCase()} (drag)`;
      const label = el("text", { x: c[0] + 3, y: -(c[1] + 3), class: "label", transform: "scale(1,-1)" }, g);
      label.textContent = name.toUpperCase();
    }
    const lo = el("text", { x: 1.5, y: -1.5, class: "label small", transform: "scale(1,-1)" }, g);
    lo.textContent = "O";
  },

  // A pair's second groove: its exported outline (part frame at θ = 0, turning with the part)
  // and its pins F′ and E′ (fixed), from the report's `partner` section.
  partner(g, report, deg) {
    const p = report.partner;
    if (!p) return;
    el("polygon", { points: pts(p.outline.map((q) => turn(q, deg))), class: "partner", id: "partner-outline" }, g);
    for (const [name, c] of [["F′", p.pins.f], ["E′", p.pins.e]]) {
      el("circle", { cx: c[0], cy: c[1], r: 1.6, class: "partner-pin" }, g);
      const label = el("text", { x: c[0] + 3, y: -(c[1] + 3), class: "label", transform: "scale(1,-1)" }, g);
      label.textContent = name;
    }
  },

  grid(g) {
    const [x0, y0, w, h] = this.box;
    for (let x = Math.ceil(x0 / 10) * 10; x < x0 + w; x += 10)
      el("line", { x1: x, y1: y0, x2: x, y2: y0 + h, class: x === 0 ? "axis" : "grid" }, g);
    for (let y = Math.ceil(y0 / 10) * 10; y < y0 + h; y += 10)
      el("line", { x1: x0, y1: y, x2: x0 + w, y2: y, class: y === 0 ? "axis" : "grid" }, g);
  },

  cable(g, view, deg) {
    if (!view.cables.length) return;
    let best = view.cables[0];
    for (const c of view.cables) if (Math.abs(c.angle_deg - deg) < Math.abs(best.angle_deg - deg)) best = c;
    if (!best.ok) return;
    el("polyline", { points: pts(best.points), class: "cable" }, g);
    for (const a of best.arcs) {
      const n = 24, list = [];
      for (let i = 0; i <= n; i++) {
        const t = ((a.start_deg + ((a.end_deg - a.start_deg) * i) / n) * Math.PI) / 180;
        list.push([a.centre[0] + a.radius * Math.cos(t), a.centre[1] + a.radius * Math.sin(t)]);
      }
      el("polyline", { points: pts(list), class: "cable" }, g);
    }
  },

  // The world point (mm) under a pointer event.
  at(svg, event) {
    const world = svg.querySelector("#world");
    const p = new DOMPoint(event.clientX, event.clientY).matrixTransform(world.getScreenCTM().inverse());
    return [p.x, p.y];
  },
};

const Curves = {
  // Draws the true-error curves (mm against the joint angle, degrees) and a marker at `deg`.
  draw(svg, series, rangeDeg, deg) {
    const W = 520, H = 220, L = 62, R = 10, T = 10, B = 30;
    svg.setAttribute("viewBox", `0 0 ${W} ${H}`);
    svg.replaceChildren();
    let lo = 0, hi = 0;
    for (const s of series) for (const p of s.points) { lo = Math.min(lo, p[1]); hi = Math.max(hi, p[1]); }
    if (hi - lo < 1e-9) { hi += 1e-3; lo -= 1e-3; }
    const pad = (hi - lo) * 0.08; lo -= pad; hi += pad;
    const X = (a) => L + ((W - L - R) * a) / rangeDeg, Y = (e) => T + ((H - T - B) * (hi - e)) / (hi - lo);
    el("rect", { x: L, y: T, width: W - L - R, height: H - T - B, class: "plot-frame" }, svg);
    el("line", { x1: L, y1: Y(0), x2: W - R, y2: Y(0), class: "axis" }, svg);
    for (let i = 0; i <= 4; i++) {
      const e = lo + ((hi - lo) * i) / 4;
      const t = el("text", { x: L - 4, y: Y(e) + 4, class: "tick", "text-anchor": "end" }, svg);
      t.textContent = e.toFixed(4);
      const a = (rangeDeg * i) / 4;
      const u = el("text", { x: X(a), y: H - 12, class: "tick", "text-anchor": "middle" }, svg);
      u.textContent = a.toFixed(0) + "°";
    }
    const yl = el("text", { x: 12, y: T + (H - T - B) / 2, class: "tick", transform: `rotate(-90 12 ${T + (H - T - B) / 2})`, "text-anchor": "middle" }, svg);
    yl.textContent = "true error (mm)";
    for (const s of series) {
      if (!s.points.length) continue;
      el("polyline", { points: s.points.map((p) => X(p[0]).toFixed(2) + "," + Y(p[1]).toFixed(2)).join(" "), class: "curve " + s.cls }, svg);
    }
    el("line", { x1: X(deg), y1: T, x2: X(deg), y2: H - B, class: "marker" }, svg);
  },
};
