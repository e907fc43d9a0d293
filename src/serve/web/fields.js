// The numeric parameters of the page, bound both ways to the YAML text.
//
// FIELDS is the one table: a key path in the spec (pin coordinates are `pins.f.x` and so on)
// with a label, unit and step. A new numeric spec key is one more line here. get(text, path)
// reads a value from the text, set(text, path, value) writes it back, changing only that value
// (comments and layout stay). Block mappings (`key: value  # comment`) and one-line flow forms
// (`f: [-45, 2]`, `f: {at: [-40, -16], diameter: 3}`, `e: {y: -40}`) are understood.
"use strict";

const FIELDS = [
  { path: "joint.range_deg", label: "Θ range", unit: "°", step: 1 },
  { path: "joint.pulley_radius", label: "r1", unit: "mm", step: 0.5 },
  { path: "joint.upper_pulley_radius", label: "upper r", unit: "mm", step: 0.5 },
  { path: "joint.home_deg", label: "home", unit: "°", step: 5 },
  { path: "pins.f.x", label: "F x", unit: "mm", step: 0.5 },
  { path: "pins.f.y", label: "F y", unit: "mm", step: 0.5 },
  { path: "pins.e.x", label: "E x", unit: "mm", step: 0.5 },
  { path: "pins.e.y", label: "E y", unit: "mm", step: 0.5 },
  { path: "pins.f.diameter", label: "guide F ⌀", unit: "mm", step: 0.5 },
  { path: "pins.e.diameter", label: "guide E ⌀", unit: "mm", step: 0.5 },
  { path: "arc_bc.l_oc", label: "l_OC", unit: "mm", step: 0.5 },
  { path: "arc_bc.dc", label: "dc", unit: "mm/°", step: 0.01 },
  { path: "arc_bc.span_deg", label: "Arc BC span", unit: "°", step: 5 },
  { path: "solver.steps", label: "N", unit: "", step: 10 },
  { path: "solver.method", label: "method", choices: ["paper", "envelope"] },
];

const Yaml = (() => {
  // The value part of a `key: value  # comment` line: [start, end) in the line.
  function valueSpan(line, keyEnd) {
    let start = keyEnd;
    while (start < line.length && line[start] === " ") start++;
    let depth = 0, end = start, quote = null;
    for (let i = start; i < line.length; i++) {
      const c = line[i];
      if (quote) { if (c === quote) quote = null; continue; }
      if (c === '"' || c === "'") quote = c;
      else if (c === "[" || c === "{") depth++;
      else if (c === "]" || c === "}") depth--;
      else if (c === "#" && depth === 0 && (i === 0 || line[i - 1] === " ")) break;
      end = i + 1;
    }
    while (end > start && line[end - 1] === " ") end--;
    return [start, end];
  }

  const indentOf = (l) => l.length - l.trimStart().length;
  const keyRe = (k) => new RegExp("^(\\s*)" + k.replace(/[.*+?^${}()|[\]\\]/g, "\\$&") + ":(\\s|$)");

  // Finds the block key `path` (a list of keys): {line, start, end} of its value, or null.
  function findBlock(lines, keys) {
    let from = 0, to = lines.length, indent = -1, found = null;
    for (const k of keys) {
      found = null;
      for (let i = from; i < to; i++) {
        const l = lines[i];
        if (!l.trim() || l.trimStart().startsWith("#")) continue;
        const ind = indentOf(l);
        if (ind <= indent) { to = i; break; }
        const m = keyRe(k).exec(l);
        if (m && (indent < 0 ? ind === 0 : true)) {
          const [s, e] = valueSpan(l, m[1].length + k.length + 1);
          found = { line: i, start: s, end: e, indent: ind };
          break;
        }
      }
      if (!found) return null;
      from = found.line + 1;
      indent = found.indent;
      let j = from;
      while (j < lines.length && (!lines[j].trim() || lines[j].trimStart().startsWith("#") || indentOf(lines[j]) > indent)) j++;
      to = j;
    }
    return found;
  }

  // In a flow text `{a: 1, b: [2, 3]}` or `[2, 3]`: the span of key `k` (or item `k` if a number).
  function flowItem(text, k) {
    const open = text[0];
    if (open !== "[" && open !== "{") return null;
    let depth = 0, itemStart = 1, index = 0;
    for (let i = 1; i < text.length; i++) {
      const c = text[i];
      if (c === "[" || c === "{") depth++;
      else if ((c === "]" || c === "}") && depth > 0) depth--;
      else if ((c === "," || c === "]" || c === "}") && depth === 0) {
        const raw = text.slice(itemStart, i);
        const lead = raw.length - raw.trimStart().length;
        const s = itemStart + lead, e = itemStart + raw.trimEnd().length;
        if (open === "[" && index === k) return [s, e];
        if (open === "{") {
          const m = /^([A-Za-z_][\w]*):\s*/.exec(text.slice(s, e));
          if (m && m[1] === k) return [s + m[0].length, e];
        }
        index++;
        itemStart = i + 1;
      }
    }
    return null;
  }

  // [line, start, end] of the value at `path`, or null. A pin is `[x, y]`, `{at: [x, y], …}`,
  // `{y: …, …}` (x follows l_oc) or the same as a block mapping.
  function locate(lines, path) {
    const keys = path.split(".");
    const b = findBlock(lines, keys);
    if (b) return [b.line, b.start, b.end];
    if (keys[0] !== "pins" || keys.length !== 3) return null;
    const xy = keys[2] === "x" ? 0 : keys[2] === "y" ? 1 : null;
    const pin = findBlock(lines, ["pins", keys[1]]) ;
    if (!pin) return null;
    let line = pin.line, offset = pin.start;
    let value = lines[line].slice(pin.start, pin.end);
    if (value === "" && xy !== null) {
      const at = findBlock(lines, ["pins", keys[1], "at"]);
      if (!at) return null;
      line = at.line; offset = at.start; value = lines[line].slice(at.start, at.end);
    } else if (value.startsWith("{") && xy !== null && !flowItem(value, keys[2])) {
      const at = flowItem(value, "at");
      if (!at) return null;
      offset += at[0]; value = value.slice(at[0], at[1]);
    }
    const item = value.startsWith("[") ? (xy === null ? null : flowItem(value, xy))
      : value.startsWith("{") ? flowItem(value, keys[2]) : null;
    return item ? [line, offset + item[0], offset + item[1]] : null;
  }

  function get(text, path) {
    const lines = text.split("\n");
    const at = locate(lines, path);
    if (!at) return null;
    const raw = lines[at[0]].slice(at[1], at[2]).trim();
    return raw === "" ? null : raw;
  }

  // Writes `value` at `path`; a missing block key is added under its section. Returns the new
  // text, or null when the key cannot be placed (a pin's x that follows l_oc, say).
  function set(text, path, value) {
    const lines = text.split("\n");
    const at = locate(lines, path);
    if (at) {
      const [i, s, e] = at;
      lines[i] = lines[i].slice(0, s) + value + lines[i].slice(e);
      return lines.join("\n");
    }
    const keys = path.split(".");
    if (keys.length !== 2) return null;
    const section = findBlock(lines, [keys[0]]);
    if (!section) {
      const tail = text.endsWith("\n") ? "" : "\n";
      return text + tail + keys[0] + ":\n  " + keys[1] + ": " + value + "\n";
    }
    lines.splice(section.line + 1, 0, "  " + keys[1] + ": " + value);
    return lines.join("\n");
  }

  // A number as the YAML gets it: at most 6 decimals, no trailing zeros.
  const num = (v) => String(Number(Number(v).toFixed(6)));

  return { get, set, num, locate };
})();
