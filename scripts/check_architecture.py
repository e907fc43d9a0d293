#!/usr/bin/env python3
"""Checks the layer rule of ARCHITECTURE.md over the `use crate::` graph of src/.

Rules (each finding is printed; the default mode exits 1 if there is any):
  layer      an edge between two top-level library modules that points to the same or a higher
             layer of the fenced ```layers block in ARCHITECTURE.md; a top-level module that the
             block does not list is itself a finding.
  circle     a strongly connected component of the file graph (both crates). An edge from a
             module file to its own descendants (containment, re-export) is not counted; a child
             using its parent or a sibling is.
  duplicate  a type name (struct, enum, union, trait, type alias) defined more than once in the
             package (the library and the binary: one name, one idea).
  length     a file in src/ over MAX_LINES lines.

Files are read by rust_source.py (beside this script). Edges come from `use` declarations
(nested groups, `self`, `as`, globs) and inline paths (`crate::a::B`, `super::x::f`, `self::x`,
and paths that start with a name a `use` brought in, such as `svg::write` after
`use crate::export::svg`). Each path is resolved to the item it names
and the edge points to the file that defines that item, following `use` re-exports; a path that
cannot be followed further stops at the longest existing module file. A bare module import
(`use crate::export::svg;`) counts only when no inline path through it resolves.

Test code (`#[cfg(test)]` items, `#[cfg(test)] mod tests;` files) is skipped for edges and
definitions by default: tests may load fixtures through higher layers without the library
depending on them. `--with-tests` counts their edges too (definitions are never counted).

Usage: scripts/check_architecture.py [--root DIR] [--report] [--map FILE] [--with-tests]
  --report   print every finding, grouped and counted, and exit 0
  --map FILE assign files to layer modules before checking, for planning moves: lines of
             `<glob> <module> [notes]`, globs over paths like src/validate/*.rs, the last
             matching line wins; unmatched files keep their own top-level module
"""

from __future__ import annotations

import argparse
import fnmatch
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path

from rust_source import SourceFile, parse_file

MAX_LINES = 650
TYPE_KINDS = ("struct", "enum", "union", "trait", "type")
PATH_HEADS = ("crate", "$crate", "self", "super")

# ---------------------------------------------------------------------------------------------
# The crate: module tree, name resolution, edges.


@dataclass
class Edge:
    src: str
    dst: str
    line: int
    path: str
    item: str | None  # the item the path names; None for a module or glob import
    kind: str  # of the item: struct, fn, ... ; "module", "glob", "?"
    def_line: int | None


class Crates:
    def __init__(self, root: Path, with_tests: bool):
        self.root = root
        self.with_tests = with_tests
        self.files: dict[str, SourceFile] = {}
        src = root / "src"
        for p in sorted(src.rglob("*.rs")):
            rel = p.relative_to(root).as_posix()
            self.files[rel] = parse_file(rel, p.read_text(encoding="utf-8"))
        self.modules: dict[str, dict[tuple, str]] = {"lib": {}, "bin": {}}
        self.unreached: list[str] = []
        self._tree()
        self._index()
        self._memo: dict = {}

    # --- module tree -------------------------------------------------------------------------

    def _tree(self) -> None:
        reached = set()
        for crate, root in (("lib", "src/lib.rs"), ("bin", "src/main.rs")):
            if root not in self.files:
                continue
            stack = [(root, (), False)]
            while stack:
                rel, mod, test = stack.pop()
                if rel in reached:
                    continue
                reached.add(rel)
                sf = self.files[rel]
                sf.crate, sf.mod, sf.test = crate, mod, sf.test or test
                self.modules[crate][mod] = rel
                p = Path(rel)
                base = p.parent if p.name in ("lib.rs", "main.rs", "mod.rs") else p.with_suffix("")
                for ctx, name, decl_test in sf.mod_decls:
                    d = base.joinpath(*ctx)
                    for cand in (d / f"{name}.rs", d / name / "mod.rs"):
                        c = cand.as_posix()
                        if c in self.files:
                            stack.append((c, mod + ctx + (name,), sf.test or decl_test))
                            break
        for rel, sf in self.files.items():
            if rel in reached:
                continue
            self.unreached.append(rel)
            parts = list(Path(rel).relative_to("src").with_suffix("").parts)
            if parts[-1] == "mod":
                parts.pop()
            sf.mod = tuple(parts)
            bin_mods = {m[0] for m in self.modules["bin"] if m}
            sf.crate = "bin" if parts and parts[0] in bin_mods else "lib"
            self.modules[sf.crate].setdefault(sf.mod, rel)

    def _counts(self, test: bool, file: SourceFile) -> bool:
        return self.with_tests or not (test or file.test)

    def _index(self) -> None:
        self.defs: dict[str, dict[tuple, list]] = {"lib": {}, "bin": {}}
        self.bindings: dict[str, dict[tuple, dict[str, list]]] = {"lib": {}, "bin": {}}
        self.globs: dict[str, dict[tuple, list]] = {"lib": {}, "bin": {}}
        for rel, sf in self.files.items():
            c = sf.crate
            for inner, test in sf.inline_mods:
                if self._counts(test, sf):
                    self.modules[c].setdefault(sf.mod + inner, rel)
            for d in sf.defs:
                if self._counts(d.test, sf):
                    self.defs[c].setdefault((sf.mod + d.mod, d.name), []).append((d, rel))
            for u in sf.uses:
                if not self._counts(u.test, sf):
                    continue
                ctx = sf.mod + u.ctx
                if u.alias is None:
                    self.globs[c].setdefault(ctx, []).append(u)
                elif u.alias != "_":
                    self.bindings[c].setdefault(ctx, {}).setdefault(u.alias, []).append(u)

    # --- resolution --------------------------------------------------------------------------

    def lookup(self, crate: str, mod: tuple, name: str, depth: int = 0, last: bool = False):
        """What `name` means in module `mod`: (module, None), (module, item) or None. As the
        last segment of a path an item wins over a module of the same name (`part::solid(..)`
        is the function `solid` that part/mod.rs re-exports, not the module)."""
        key = (crate, mod, name, last)
        if key in self._memo:
            return self._memo[key]
        if depth > 24:
            return None
        self._memo[key] = None  # a cycle of re-exports resolves to nothing
        result = None
        is_mod = mod + (name,) in self.modules[crate]
        if is_mod and not last:
            result = (mod + (name,), None)
        elif (mod, name) in self.defs[crate]:
            result = (mod, name)
        else:
            fallback = None  # a module the name is bound to, when an item was wanted
            for u in self.bindings[crate].get(mod, {}).get(name, []):
                r = self.resolve(crate, mod, u.segs, depth + 1, last)
                if r and (r[1] is not None or not last):
                    result = r
                    break
                fallback = fallback or r
            if result is None and is_mod:
                result = (mod + (name,), None)
            result = result or fallback
            if result is None:
                for g in self.globs[crate].get(mod, []):
                    base = self.resolve(crate, mod, g.segs, depth + 1) if g.segs else None
                    if base and base[1] is None and base[0] != mod:
                        result = self.lookup(crate, base[0], name, depth + 1)
                        if result:
                            break
        self._memo[key] = result
        return result

    def resolve(self, crate: str, ctx: tuple, segs: tuple, depth: int = 0, last: bool = True):
        """The path `segs` written in module `ctx`: (module, None) for a module, (module, item)
        for an item (or a name the module does not define), None outside the crate. With
        `last` false the path is the prefix of a longer one, so a module wins its last name."""
        if not segs:
            return None
        first = segs[0]
        if first in ("crate", "$crate"):
            cur, rest = (), segs[1:]
        elif first in ("self", "super"):
            cur, k = ctx, 0
            while k < len(segs) and segs[k] in ("self", "super"):
                if segs[k] == "super":
                    if not cur:
                        return None
                    cur = cur[:-1]
                k += 1
            rest = segs[k:]
        else:
            r = self.lookup(crate, ctx, first, depth + 1, last=last and len(segs) == 1)
            if r is None or r[1] is not None:
                return r
            cur, rest = r[0], segs[1:]
        for k, name in enumerate(rest):
            r = self.lookup(crate, cur, name, depth + 1, last=last and k == len(rest) - 1)
            if r is None:
                return (cur, name)
            if r[1] is not None:
                return r
            cur = r[0]
        return (cur, None)

    def file_of(self, crate: str, mod: tuple) -> str | None:
        while mod not in self.modules[crate] and mod:
            mod = mod[:-1]
        return self.modules[crate].get(mod)

    def definition(self, crate: str, mod: tuple, item: str):
        found = self.defs[crate].get((mod, item))
        if not found:
            return "?", None
        d, _ = found[0]
        return d.kind, d.line

    # --- edges -------------------------------------------------------------------------------

    def edges(self) -> list[Edge]:
        out: dict[tuple, Edge] = {}

        def add(e: Edge) -> None:
            key = (e.src, e.dst, e.item, e.kind)
            if key not in out or out[key].line > e.line:
                out[key] = e

        for rel, sf in self.files.items():
            c = sf.crate
            module_imports = []
            for u in sf.uses:
                if not self._counts(u.test, sf):
                    continue
                r = self.resolve(c, sf.mod + u.ctx, u.segs)
                if r is None:
                    continue
                mod, item = r
                dst = self.file_of(c, mod)
                if dst is None or dst == rel:
                    continue
                path = "::".join(u.segs) + ("::*" if u.alias is None else "")
                if u.alias is None:
                    add(Edge(rel, dst, u.line, path, None, "glob", None))
                elif item is None:
                    module_imports.append((u, Edge(rel, dst, u.line, path, None, "module", None)))
                else:
                    kind, line = self.definition(c, mod, item)
                    add(Edge(rel, dst, u.line, path, item, kind, line))
            through = set()
            for p in sf.paths:
                if not self._counts(p.test, sf):
                    continue
                ctx = sf.mod + p.ctx
                r = self.resolve(c, ctx, p.segs)
                if r is None:
                    continue
                if p.segs[0] not in PATH_HEADS:
                    through.add(p.segs[0])
                mod, item = r
                dst = self.file_of(c, mod)
                if dst is None or dst == rel:
                    continue
                if item is None:
                    add(Edge(rel, dst, p.line, "::".join(p.segs), None, "module", None))
                else:
                    kind, line = self.definition(c, mod, item)
                    add(Edge(rel, dst, p.line, "::".join(p.segs), item, kind, line))
            for u, e in module_imports:
                if u.alias not in through:
                    add(e)
        return sorted(out.values(), key=lambda e: (e.src, e.line, e.dst, e.path))

    def counted(self, e: Edge) -> bool:
        """False for an edge from a module file to its own descendants (containment)."""
        a, b = self.files[e.src], self.files[e.dst]
        if a.crate != b.crate:
            return True
        return not (len(b.mod) > len(a.mod) and b.mod[:len(a.mod)] == a.mod)


# ---------------------------------------------------------------------------------------------
# Rules.


def read_layers(doc: Path) -> list[list[str]]:
    """The ```layers block of ARCHITECTURE.md: one layer a line, lowest first; the line's first
    field names the module (several on one layer: `a,b`), the rest describes it. Indented lines
    continue the description; `#` lines are comments."""
    text = doc.read_text(encoding="utf-8")
    m = re.search(r"^```layers[ \t]*\n(.*?)^```", text, re.S | re.M)
    if not m:
        raise SystemExit(f"check_architecture: no ```layers block in {doc}")
    layers = []
    for line in m.group(1).splitlines():
        if line.strip() and not line[0].isspace() and not line.startswith("#"):
            layers.append([n for n in line.split()[0].split(",") if n])
    return layers


def read_map(path: Path) -> list[tuple[str, str]]:
    rules = []
    for line in path.read_text(encoding="utf-8").splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            fields = line.split()
            if len(fields) < 2:
                raise SystemExit(f"check_architecture: bad map line: {line!r}")
            rules.append((fields[0], fields[1]))
    return rules


def strongly_connected(nodes: list[str], adj: dict[str, set]) -> list[list[str]]:
    """Tarjan's algorithm, iterative; components of more than one file, sorted."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    on, stack, comps = set(), [], []
    counter = 0
    for root in nodes:
        if root in index:
            continue
        work = [(root, iter(sorted(adj.get(root, ()))))]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on.add(root)
        while work:
            v, it = work[-1]
            w = next(it, None)
            if w is not None:
                if w not in index:
                    index[w] = low[w] = counter
                    counter += 1
                    stack.append(w)
                    on.add(w)
                    work.append((w, iter(sorted(adj.get(w, ())))))
                elif w in on:
                    low[v] = min(low[v], index[w])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                comp = []
                while True:
                    w = stack.pop()
                    on.discard(w)
                    comp.append(w)
                    if w == v:
                        break
                if len(comp) > 1:
                    comps.append(sorted(comp))
    return sorted(comps)


def _shortest_cycle(comp: set, adj: dict[str, set], start: str) -> list[str]:
    prev = {start: None}
    queue = [start]
    for v in queue:
        for w in sorted(adj.get(v, ())):
            if w == start:
                cycle = [v]
                while prev[cycle[-1]] is not None:
                    cycle.append(prev[cycle[-1]])
                return list(reversed(cycle)) + [start]
            if w in comp and w not in prev:
                prev[w] = v
                queue.append(w)
    return [start]


@dataclass
class Findings:
    unlisted: dict = field(default_factory=dict)  # module -> files
    layer: list = field(default_factory=list)  # (edge, from module, to module, from, to layer)
    circles: list = field(default_factory=list)  # (files, shortest cycle, edges inside)
    duplicates: dict = field(default_factory=dict)  # name -> [(file, line, kind)]
    long: list = field(default_factory=list)  # (file, lines)
    unreached: list = field(default_factory=list)

    def count(self) -> int:
        return (len(self.unlisted) + len(self.layer) + len(self.circles) + len(self.duplicates)
                + len(self.long))


def check(root: Path, with_tests: bool = False, mapping: list | None = None) -> Findings:
    crates = Crates(root, with_tests)
    layers = read_layers(root / "ARCHITECTURE.md")
    level = {name: k for k, names in enumerate(layers) for name in names}
    f = Findings(unreached=crates.unreached)

    def module_of(rel: str) -> str | None:
        sf = crates.files[rel]
        if sf.crate != "lib" or not sf.mod:
            return None
        name = sf.mod[0]
        for pattern, target in mapping or ():
            if fnmatch.fnmatch(rel, pattern):
                name = target
        return name

    for rel in crates.files:
        m = module_of(rel)
        if m is not None and m not in level:
            f.unlisted.setdefault(m, []).append(rel)

    every = crates.edges()
    edges = [e for e in every if crates.counted(e)]
    # A module file's edge to a child the map puts in another module is no longer containment.
    for e in every if mapping else edges:
        a, b = module_of(e.src), module_of(e.dst)
        if a is None or b is None or a == b or a not in level or b not in level:
            continue
        if level[b] >= level[a]:
            f.layer.append((e, a, b, level[a], level[b]))

    adj: dict[str, set] = {}
    by_pair: dict[tuple, list] = {}
    for e in edges:
        adj.setdefault(e.src, set()).add(e.dst)
        by_pair.setdefault((e.src, e.dst), []).append(e)
    for comp in strongly_connected(sorted(crates.files), adj):
        members = set(comp)
        inside = [e for (s, d), es in sorted(by_pair.items()) if s in members and d in members
                  for e in es]
        f.circles.append((comp, _shortest_cycle(members, adj, comp[0]), inside))

    types: dict[str, list] = {}
    for rel, sf in crates.files.items():
        if sf.test:
            continue
        for d in sf.defs:
            if d.kind in TYPE_KINDS and not d.test:
                types.setdefault(d.name, []).append((rel, d.line, d.kind))
    f.duplicates = {n: sorted(v) for n, v in sorted(types.items()) if len(v) > 1}

    f.long = sorted((rel, sf.lines) for rel, sf in crates.files.items() if sf.lines > MAX_LINES)
    return f


# ---------------------------------------------------------------------------------------------
# Output.


def _item(e: Edge) -> str:
    if e.item is None:
        return f"({e.kind} import)"
    where = f" at {e.dst}:{e.def_line}" if e.def_line else f" in {e.dst}"
    return f"[{e.kind} {e.item}{where}]"


def render(f: Findings, mapped: bool) -> str:
    out = []
    if f.unlisted:
        out.append(f"== modules not in the layers block ({len(f.unlisted)})")
        for m, files in sorted(f.unlisted.items()):
            out.append(f"  {m}: {len(files)} files: " + " ".join(sorted(files)))
    if f.layer:
        groups: dict[tuple, list] = {}
        for e, a, b, la, lb in f.layer:
            groups.setdefault((a, b, la, lb), []).append(e)
        out.append(f"== edges to the same or a higher layer ({len(f.layer)} edges, "
                   f"{len(groups)} module pairs)" + (" after the map" if mapped else ""))
        for (a, b, la, lb), es in sorted(groups.items(), key=lambda g: (g[0][2], g[0][0], g[0][1])):
            word = "same layer" if la == lb else "up"
            out.append(f"  {a} ({la}) -> {b} ({lb}), {word}: {len(es)}")
            for e in es:
                out.append(f"    {e.src}:{e.line} -> {e.dst}  {e.path}  {_item(e)}")
    if f.circles:
        out.append(f"== import circles ({len(f.circles)})")
        for k, (comp, cycle, inside) in enumerate(f.circles, 1):
            out.append(f"  circle {k}: {len(comp)} files; shortest through {comp[0]}: "
                       + " -> ".join(cycle))
            for e in inside:
                out.append(f"    {e.src}:{e.line} -> {e.dst}  {e.path}  {_item(e)}")
    if f.duplicates:
        out.append(f"== type names defined more than once ({len(f.duplicates)})")
        for name, defs in f.duplicates.items():
            out.append(f"  {name}: " + ", ".join(f"{r}:{ln} {k}" for r, ln, k in defs))
    if f.long:
        out.append(f"== files over {MAX_LINES} lines ({len(f.long)})")
        for rel, n in f.long:
            out.append(f"  {rel}: {n} lines")
    if f.unreached:
        out.append(f"== note: files no `mod` declaration reaches ({len(f.unreached)}), "
                   "placed by their path")
        out += [f"  {r}" for r in f.unreached]
    out.append(f"check_architecture: {len(f.unlisted)} unlisted modules, {len(f.layer)} layer "
               f"edges, {len(f.circles)} circles, {len(f.duplicates)} duplicate type names, "
               f"{len(f.long)} long files")
    return "\n".join(out)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--root", type=Path, default=Path(__file__).resolve().parent.parent)
    ap.add_argument("--report", action="store_true", help="print every finding, exit 0")
    ap.add_argument("--map", type=Path, help="assign files to layer modules (planning)")
    ap.add_argument("--with-tests", action="store_true", help="count edges of test code too")
    args = ap.parse_args(argv)
    mapping = read_map(args.map) if args.map else None
    f = check(args.root, args.with_tests, mapping)
    print(render(f, mapping is not None))
    return 0 if args.report or f.count() == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
