// The page: the editor and its located errors, the parameter fields, the drawings, the
// figures and findings, the downloads and the search. Every change asks /api/live (debounced);
// each request has a sequence number and an answer older than the one shown is dropped. When
// the text has been still for a moment, /api/analyze (check --json, with the tolerance budget)
// fills in the as-built p95.
"use strict";

const $ = (id) => document.getElementById(id);
const editor = $("editor");
const FORMATS = [["dxf", "DXF"], ["stl", "STL"], ["svg", "SVG"], ["json", "report"], ["step", "STEP"], ["3mf", "3MF"], ["cut-svg", "cut SVG"], ["shop", "shop drawing"]];
const LIVE_DELAY = 120, FULL_DELAY = 700, LINE = 18, PAD = 6;

const state = {
  seq: 0, applied: 0, inflight: 0, timer: null, fullTimer: null,
  report: null, view: null, tolerance: null, deg: 0, drag: null, pins: null,
  job: null, winner: null, play: null,
};

const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;" })[c]);
const fmt = (v, d = 6, sign = true) => (v === null || v === undefined ? "—" : (sign && v >= 0 ? "+" : "") + Number(v).toFixed(d));

// An estimate with its 95 % confidence interval, to the decimals the interval supports (the
// first its half-width reaches, at most 6): check's and the drawing's rule
// (geom::format::with_interval).
function withInterval(v, ci) {
  if (v === null || v === undefined) return "—";
  if (!ci) return fmt(v, 4, false);
  const half = (ci[1] - ci[0]) / 2;
  const d = Number.isFinite(half) && half > 0 ? Math.min(6, Math.max(0, Math.ceil(-Math.log10(half)))) : 6;
  return `${v.toFixed(d)} (95 % CI ${ci[0].toFixed(d)}–${ci[1].toFixed(d)})`;
}

// ---- analysis requests -------------------------------------------------------------------

function schedule(delay = LIVE_DELAY) {
  clearTimeout(state.timer);
  clearTimeout(state.fullTimer);
  state.timer = setTimeout(() => { state.timer = null; analyze(); }, delay);
}

async function analyze() {
  const my = ++state.seq;
  const text = editor.value;
  state.inflight++;
  busy();
  try {
    const r = await fetch("/api/live", { method: "POST", body: text });
    const body = await r.json();
    if (my <= state.applied) return; // a newer answer is already shown
    state.applied = my;
    if (r.status === 400 || r.status === 422) {
      // 422: the loader takes the spec, the server's caps do not (the same located problems).
      showErrors(body.problems || [{ message: body.error }]);
      status(r.status === 400 ? "spec errors" : "over the server's caps", "errors");
      stale(true);
    } else if (r.ok) {
      showErrors([]);
      state.report = body.report;
      state.view = body.view;
      state.tolerance = null;
      state.pins = null;
      stale(false);
      render();
      scheduleFull(my, text);
    } else {
      status("error " + r.status + ": " + (body.error || ""), "errors");
    }
  } catch (e) {
    status("server unreachable", "errors");
  } finally {
    state.inflight--;
    busy();
  }
}

function scheduleFull(my, text) {
  clearTimeout(state.fullTimer);
  state.fullTimer = setTimeout(async () => {
    state.fullTimer = null;
    if (my !== state.seq) return;
    state.inflight++;
    busy();
    try {
      const r = await fetch("/api/analyze", { method: "POST", body: text });
      const report = await r.json();
      if (r.ok && my === state.seq && my === state.applied) {
        state.tolerance = report.tolerance;
        figures();
      }
    } finally {
      state.inflight--;
      busy();
    }
  }, FULL_DELAY);
}

// Whether every change has been answered (the browser tests wait for this).
window.pulleygenIdle = () => state.timer === null && state.fullTimer === null && state.inflight === 0 && state.applied === state.seq;

function busy() {
  $("busy").textContent = state.inflight || state.timer ? "computing…" : "";
  document.body.dataset.applied = state.applied;
}

function status(text, cls) {
  const s = $("status");
  s.textContent = text;
  s.className = "badge " + (cls || "");
}

function stale(on) {
  $("profile").classList.toggle("stale", on);
  $("curves").classList.toggle("stale", on);
}

// ---- editor and its errors ---------------------------------------------------------------

let problems = [];

function showErrors(list) {
  problems = list;
  const ul = $("errors");
  ul.replaceChildren();
  for (const p of list) {
    const li = document.createElement("li");
    li.textContent = p.message;
    if (p.line) li.onclick = () => jumpTo(p.line, p.column || 1);
    ul.appendChild(li);
  }
  backdrop();
}

function backdrop() {
  const lines = editor.value.split("\n");
  const byLine = new Map();
  for (const p of problems) if (p.line) byLine.set(p.line, byLine.get(p.line) || p);
  const html = lines.map((l, i) => {
    const p = byLine.get(i + 1);
    if (!p) return esc(l);
    const c = Math.max(0, Math.min((p.column || 1) - 1, l.length));
    const at = l.length > c ? l[c] : " ";
    return `<span class="err-line" data-line="${i + 1}">${esc(l.slice(0, c))}<span class="err-col">${esc(at)}</span>${esc(l.slice(c + 1))}</span>`;
  });
  $("backdrop").innerHTML = html.join("\n") + "\n";
  placeInline();
}

let charWidth = null;
function measureChar() {
  const s = document.createElement("span");
  s.style.font = getComputedStyle(editor).font;
  s.style.position = "absolute";
  s.style.visibility = "hidden";
  s.textContent = "0".repeat(100);
  document.body.appendChild(s);
  charWidth = s.getBoundingClientRect().width / 100;
  s.remove();
}

// The first located problem, as a label just under its line and column.
function placeInline() {
  const box = $("inline-error");
  const p = problems.find((q) => q.line);
  if (!p) { box.hidden = true; return; }
  if (charWidth === null) measureChar();
  box.hidden = false;
  box.textContent = p.message;
  box.dataset.line = p.line;
  box.dataset.column = p.column || 1;
  box.style.top = PAD + p.line * LINE - editor.scrollTop + "px";
  box.style.left = Math.max(2, PAD + ((p.column || 1) - 1) * charWidth - editor.scrollLeft) + "px";
}

function jumpTo(line, column) {
  const lines = editor.value.split("\n");
  let pos = 0;
  for (let i = 0; i < line - 1 && i < lines.length; i++) pos += lines[i].length + 1;
  pos += column - 1;
  editor.focus();
  editor.setSelectionRange(pos, pos);
  editor.scrollTop = Math.max(0, (line - 5) * LINE);
}

editor.addEventListener("input", () => { backdrop(); syncFields(); schedule(); });
editor.addEventListener("scroll", () => {
  $("backdrop").scrollTop = editor.scrollTop;
  $("backdrop").scrollLeft = editor.scrollLeft;
  placeInline();
});

// Replaces the text (fields, drags, the search's winner) and asks for an analysis.
function setText(text, delay) {
  const top = editor.scrollTop;
  editor.value = text;
  editor.scrollTop = top;
  backdrop();
  syncFields();
  schedule(delay);
}

// ---- parameter fields --------------------------------------------------------------------

function buildFields() {
  const box = $("fields");
  for (const f of FIELDS) {
    const label = document.createElement("label");
    label.textContent = f.label + (f.unit ? ` (${f.unit})` : "");
    let input;
    if (f.choices) {
      input = document.createElement("select");
      for (const c of f.choices) input.add(new Option(c, c));
    } else {
      input = document.createElement("input");
      input.type = "number";
      input.step = f.step;
    }
    input.id = "field-" + f.path.replace(/\./g, "-");
    input.dataset.path = f.path;
    input.addEventListener("input", () => {
      if (input.value === "") return;
      const value = f.choices ? input.value : Yaml.num(input.value);
      const text = Yaml.set(editor.value, f.path, value);
      if (text !== null) setText(text);
    });
    label.appendChild(input);
    box.appendChild(label);
  }
}

function syncFields() {
  const text = editor.value;
  for (const f of FIELDS) {
    const input = document.getElementById("field-" + f.path.replace(/\./g, "-"));
    const v = Yaml.get(text, f.path);
    const settable = v !== null || Yaml.set(text, f.path, "0") !== null;
    input.disabled = !settable;
    input.title = settable ? f.path : `${f.path}: not in this spec's form (e.g. x follows l_oc)`;
    if (document.activeElement !== input) input.value = v === null ? "" : v;
  }
}

// ---- drawings ------------------------------------------------------------------------------

function angleCount() { return state.view ? state.view.cables.length : 31; }

function render() {
  const v = state.view, r = state.report;
  $("angle").max = Math.max(1, angleCount() - 1);
  state.deg = (Number($("angle").value) * v.range_deg) / Math.max(1, angleCount() - 1);
  $("angle-out").textContent = state.deg.toFixed(1) + "°";
  draw();
  figures();
  findings();
  status(r.status === "satisfied" ? (v.passed ? "passed" : "failed validation") : r.status, v.passed ? "passed" : "failed");
  for (const b of document.querySelectorAll("#downloads button")) b.disabled = !v.has_part && b.dataset.format !== "json";
}

function draw() {
  const r = state.report, v = state.view;
  if (!r) return;
  Profile.draw($("profile"), r, v, state.deg, state.pins);
  const curve = r.validation.rotation.curve;
  const k = Math.max(1, Math.ceil(curve.length / 451));
  const own = curve.filter((_, i) => i % k === 0 || i === curve.length - 1).map((p) => [p.angle_deg, p.error]);
  Curves.draw($("curves"), [
    { points: v.paper_curve, cls: "paper" },
    { points: v.envelope_curve, cls: "envelope" },
    { points: own, cls: "true" },
  ], v.range_deg, state.deg);
}

function figures() {
  const r = state.report;
  if (!r) return;
  // No methods section when the paper's method cannot take the design (an Arc BC span other
  // than 90°); a pair's report carries its partner groove.
  const m = r.methods || null, rot = r.validation.rotation, partner = r.partner || null;
  const all = state.tolerance && state.tolerance.monte_carlo ? state.tolerance.monte_carlo.all : null;
  const p95 = all ? all.p95 : null;
  const na = "—";
  const rows = [
    ["status", "status", r.status, r.status],
    ["e_peak", "e_peak (mm)", fmt(r.e_peak), r.e_peak],
    ["e_max_eq21", "e_max_eq21 (mm)", fmt(r.e_max_eq21), r.e_max_eq21],
    ["e_final", "final e_t (mm)", fmt(r.e_final), r.e_final],
    ["e1", "E1, forced on any convex Arc AB (mm)", m ? fmt(m.e1, 6, false) : na, m ? m.e1 : ""],
    ["coupling", "upper-joint coupling (°)", fmt(r.figures.coupling_angle_deg, 3), r.figures.coupling_angle_deg],
    ["rotation_peak", `rotation check peak (mm) at ${rot.peak.angle_deg.toFixed(1)}°`, fmt(rot.peak.error), rot.peak.error],
    ["paper", "paper method, same pins (mm)", m ? fmt(m.paper.e_peak) : na, m ? m.paper.e_peak : ""],
    ["envelope", "envelope method, same pins (mm)", m ? fmt(m.envelope.e_peak) : na, m ? m.envelope.e_peak : ""],
    ["p95", "as built p95, all sources (mm)", state.tolerance === null ? "…" : withInterval(p95, all && all.p95_ci95), p95],
  ];
  if (partner) {
    rows.push(["partner", `partner groove e_peak (mm) at ${partner.e_peak_at_deg.toFixed(1)}°`, fmt(partner.e_peak), partner.e_peak]);
    rows.push(["partner_status", "pair", partner.status, partner.status]);
  }
  const advice = m ? m.advice
    : "The paper's method cannot take this design (its Arc BC span is not 90°), so the methods are not compared.";
  $("figures").innerHTML = rows.map(([id, label, shown, raw]) =>
    `<tr><td>${esc(label)}</td><td id="fig-${id}" data-value="${esc(raw)}">${esc(shown)}</td></tr>`).join("") +
    `<tr><td colspan="2" class="advice">${esc(advice)}</td></tr>`;
}

function findings() {
  const list = state.report.validation.findings;
  $("findings").innerHTML = list.length
    ? list.map((f) => `<li class="${f.severity}"><b>${f.severity}</b> [${esc(f.check)}] ${esc(f.message)}</li>`).join("")
    : "<li>no findings</li>";
}

// Dragging pins F and E (0.1 mm steps); the text follows, the analysis follows the text.
function startDrag(ev) {
  const name = ev.target.dataset && ev.target.dataset.pin;
  if (!name || !state.report) return;
  ev.preventDefault();
  state.drag = name;
  state.pins = state.report.pins.map((p) => p.centre.slice());
  $("profile").setPointerCapture(ev.pointerId);
}

function moveDrag(ev) {
  if (!state.drag) return;
  const [x, y] = Profile.at($("profile"), ev).map((v) => Math.round(v * 10) / 10);
  const i = state.drag === "f" ? 0 : 1;
  let text = editor.value;
  const tx = Yaml.set(text, `pins.${state.drag}.x`, Yaml.num(x));
  if (tx !== null && Yaml.get(text, `pins.${state.drag}.x`) !== null) { text = tx; state.pins[i][0] = x; }
  const ty = Yaml.set(text, `pins.${state.drag}.y`, Yaml.num(y));
  if (ty !== null) { text = ty; state.pins[i][1] = y; }
  Profile.draw($("profile"), state.report, state.view, state.deg, state.pins);
  setText(text, 60);
}

function endDrag() {
  if (!state.drag) return;
  state.drag = null;
  schedule(0);
}

// ---- downloads -----------------------------------------------------------------------------

function buildDownloads() {
  const nav = $("downloads");
  for (const [format, label] of FORMATS) {
    const b = document.createElement("button");
    b.textContent = label;
    b.id = "download-" + format;
    b.dataset.format = format;
    b.onclick = () => download(format);
    nav.insertBefore(b, nav.lastElementChild);
  }
}

async function download(format) {
  const allow = $("allow-invalid").checked;
  const r = await fetch(`/api/build?format=${format}&allow_invalid=${allow}`, { method: "POST", body: editor.value });
  if (!r.ok) {
    const body = await r.json().catch(() => ({}));
    status(`${format}: ${body.error || r.status}`, "errors");
    return;
  }
  const m = /filename="([^"]+)"/.exec(r.headers.get("content-disposition") || "");
  const a = document.createElement("a");
  a.href = URL.createObjectURL(await r.blob());
  a.download = m ? m[1] : "pulleygen." + format;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10000);
}

// ---- search --------------------------------------------------------------------------------

async function searchStart() {
  const r = await fetch("/api/search", { method: "POST", body: editor.value });
  const body = await r.json();
  if (r.status !== 202) { $("search-status").textContent = body.error || (body.problems || []).map((p) => p.message).join("\n"); return; }
  state.job = body.id;
  state.winner = null;
  $("search-load").hidden = true;
  $("search-start").disabled = true;
  $("search-cancel").disabled = false;
  poll(body.id);
}

async function poll(id) {
  if (state.job !== id) return;
  const s = await (await fetch(`/api/search/${id}`)).json();
  const p = $("search-progress");
  p.max = Math.max(1, s.total);
  p.value = s.done;
  let line = s.state === "queued" ? "waiting for the searches before it"
    : `stage ${s.stage}/2 ${s.stage_name}: ${s.done}/${s.total} sets, ${(s.elapsed_ms / 1000).toFixed(1)} s`;
  if (s.state === "running" || s.state === "queued") {
    $("search-status").textContent = line;
    setTimeout(() => poll(id), 250);
    return;
  }
  $("search-start").disabled = false;
  $("search-cancel").disabled = true;
  state.job = null;
  if (s.state === "done" && s.best) {
    const [fx, fy, ex, ey, loc, dc] = s.best.params;
    line += `\nwinner at N = ${s.best.steps}: e_peak ${fmt(s.best.e_peak)} mm\nF (${fx}, ${fy}) E (${ex}, ${ey}) l_oc ${loc} dc ${dc}`;
    state.winner = s.best.yaml;
    $("search-load").hidden = false;
  } else {
    line += `\n${s.state}${s.message ? ": " + s.message : ""}`;
  }
  $("search-status").textContent = line;
  $("search-status").dataset.state = s.state;
}

async function searchCancel() {
  if (state.job === null) return;
  await fetch(`/api/search/${state.job}`, { method: "DELETE" });
}

// ---- start -----------------------------------------------------------------------------------

function setAngle() {
  const n = Math.max(1, angleCount() - 1);
  state.deg = state.view ? (Number($("angle").value) * state.view.range_deg) / n : 0;
  $("angle-out").textContent = state.deg.toFixed(1) + "°";
  draw();
}

async function start() {
  buildFields();
  buildDownloads();
  const profile = $("profile");
  profile.addEventListener("pointerdown", startDrag);
  profile.addEventListener("pointermove", moveDrag);
  profile.addEventListener("pointerup", endDrag);
  profile.addEventListener("pointercancel", endDrag);
  $("angle").addEventListener("input", setAngle);
  $("play").onclick = () => {
    if (state.play) { clearInterval(state.play); state.play = null; $("play").textContent = "▶"; return; }
    $("play").textContent = "❚❚";
    state.play = setInterval(() => {
      const a = $("angle");
      a.value = (Number(a.value) + 1) % (Number(a.max) + 1);
      setAngle();
    }, 120);
  };
  $("search-start").onclick = searchStart;
  $("search-cancel").onclick = searchCancel;
  $("search-load").onclick = () => { if (state.winner) { Profile.box = null; setText(state.winner, 0); } };
  const initial = await (await fetch("/api/spec")).json();
  $("file").textContent = initial.file;
  editor.value = initial.text;
  backdrop();
  syncFields();
  schedule(0);
}

start();
