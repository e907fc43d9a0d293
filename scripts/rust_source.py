"""Reads one Rust source file the way check_architecture.py needs it: comments and literals
blanked (line numbers kept), then tokens; the module-level items it defines, its `use` trees,
the inline paths it writes (`crate::a::B`, `super::f`, `x::y`) and its `mod x;` declarations,
each marked when it is test code (`#[cfg(test)]`). Not a Rust parser: enough of the grammar for
items, attributes, `use` and paths, and nothing else. Python 3.11, standard library only."""

from __future__ import annotations

import re
from dataclasses import dataclass, field

ITEM_KINDS = ("struct", "enum", "trait", "type", "fn", "const", "static", "mod")
MODIFIERS = ("pub", "unsafe", "async", "default", "extern", "crate")

# ---------------------------------------------------------------------------------------------
# Lexing: comments and literals become spaces (newlines kept, so line numbers stay), then tokens.

_STRING = re.compile(r'"(?:[^"\\]|\\.)*"', re.S)
_CHAR = re.compile(r"'(?:[^'\\\n]|\\x[0-9a-fA-F]{2}|\\u\{[0-9a-fA-F]{1,6}\}|\\.)'")
_NEXT = re.compile(r"/[/*]|[\"']")
_TOKEN = re.compile(r"r#[A-Za-z_]\w*|\$crate|[A-Za-z_]\w*|::|\d[\w.]*|\S")
_IDENT = re.compile(r"(?:r#)?[A-Za-z_]\w*$")


def _blank(s: str) -> str:
    if "\n" not in s:
        return " " * len(s)
    return "\n".join(" " * len(part) for part in s.split("\n"))


def _ident_char(c: str) -> bool:
    return c.isalnum() or c == "_"


def _block_comment_end(text: str, start: int) -> int:
    """End (exclusive) of the block comment opening at `start`; block comments nest."""
    depth, i, n = 0, start, len(text)
    while i < n:
        if text.startswith("/*", i):
            depth += 1
            i += 2
        elif text.startswith("*/", i):
            depth -= 1
            i += 2
            if depth == 0:
                return i
        else:
            i += 1
    return n


def strip(text: str) -> str:
    """The source with comments, strings and char literals blanked; lifetimes are kept."""
    out, i, n = [], 0, len(text)
    while True:
        m = _NEXT.search(text, i)
        if not m:
            out.append(text[i:])
            return "".join(out)
        j = m.start()
        tok = m.group()
        if tok == "//":
            k = text.find("\n", j)
            k = n if k < 0 else k
            out += [text[i:j], " " * (k - j)]
            i = k
        elif tok == "/*":
            k = _block_comment_end(text, j)
            out += [text[i:j], _blank(text[j:k])]
            i = k
        elif tok == '"':
            p, hashes = j - 1, 0
            while p >= 0 and text[p] == "#":
                hashes += 1
                p -= 1
            start = j
            if p >= 0 and text[p] == "r" and (p == 0 or not _ident_char(text[p - 1]) or (
                    text[p - 1] == "b" and (p == 1 or not _ident_char(text[p - 2])))):
                start = p - 1 if p >= 1 and text[p - 1] == "b" else p
                close = text.find('"' + "#" * hashes, j + 1)
                k = n if close < 0 else close + 1 + hashes
            else:  # a b"..." prefix stays as a harmless `b` token
                sm = _STRING.match(text, j)
                k = sm.end() if sm else n
            out += [text[i:start], _blank(text[start:k])]
            i = k
        else:  # a quote: a char literal, or a lifetime / label (kept)
            cm = _CHAR.match(text, j)
            if cm:
                out += [text[i:j], _blank(cm.group())]
                i = cm.end()
            else:
                out.append(text[i:j + 1])
                i = j + 1


def tokenize(text: str) -> tuple[list[str], list[int]]:
    """Tokens and their line numbers; no token spans a line once literals are blanked."""
    toks, lines = [], []
    for number, line in enumerate(text.split("\n"), 1):
        found = _TOKEN.findall(line)
        toks += found
        lines += [number] * len(found)
    return toks, lines


def match_brackets(toks: list[str]) -> list[int]:
    match = [-1] * len(toks)
    stack = []
    for i, t in enumerate(toks):
        if t in ("(", "[", "{"):
            stack.append(i)
        elif t in (")", "]", "}") and stack:
            j = stack.pop()
            match[i], match[j] = j, i
    return match


def is_ident(t: str) -> bool:
    return bool(_IDENT.match(t))


# ---------------------------------------------------------------------------------------------
# Parsing one file: item definitions, `use` trees, inline paths, `mod x;` declarations.


@dataclass
class Def:
    name: str
    kind: str
    line: int
    mod: tuple
    test: bool


@dataclass
class Use:
    ctx: tuple  # the module the declaration sits in
    segs: tuple  # the path as written, leaf included (for `self`: the prefix)
    alias: str | None  # None for a glob
    line: int
    test: bool


@dataclass
class InlinePath:
    ctx: tuple
    segs: tuple
    line: int
    test: bool


@dataclass
class SourceFile:
    rel: str
    lines: int
    crate: str = "lib"
    mod: tuple = ()
    test: bool = False  # the whole file is test code
    defs: list = field(default_factory=list)
    uses: list = field(default_factory=list)
    paths: list = field(default_factory=list)
    mod_decls: list = field(default_factory=list)  # (ctx, name, test)
    inline_mods: list = field(default_factory=list)  # (relative mod path, test)


def _is_cfg_test(toks: list[str]) -> bool:
    return toks == ["cfg", "(", "test", ")"]


class _Parser:
    def __init__(self, sf: SourceFile, text: str):
        self.sf = sf
        self.toks, self.lines = tokenize(strip(text))
        self.match = match_brackets(self.toks)
        n = len(self.toks)
        self.skip = bytearray(n)  # 1: inside a `use` declaration (its paths are read there)
        self.test = bytearray(n)  # 1: test code
        self.ctx_ranges = []  # (start, end, relative mod path) of inline modules

    def run(self) -> None:
        self.module(0, len(self.toks), (), False)
        self.inline_paths()

    def _mark(self, arr: bytearray, s: int, e: int) -> None:
        arr[s:e] = b"\x01" * (e - s)

    def _attribute(self, i: int, end: int):
        """(index after the attribute, is cfg(test), inner) if an attribute starts at i."""
        toks = self.toks
        j, inner = i + 1, False
        if j < end and toks[j] == "!":
            j, inner = j + 1, True
        if j < end and toks[j] == "[" and self.match[j] > j:
            k = self.match[j]
            return k + 1, _is_cfg_test(toks[j + 1:k]), inner
        return None

    def module(self, i: int, end: int, ctx: tuple, test: bool) -> None:
        toks, match = self.toks, self.match
        pending = False
        while i < end:
            t = toks[i]
            if t == "#":
                attr = self._attribute(i, end)
                if attr:
                    i, cfg_test, inner = attr
                    if cfg_test and inner:
                        test = True
                        if not ctx:
                            self.sf.test = True
                        self._mark(self.test, i, end)
                    elif cfg_test:
                        pending = True
                    continue
                i += 1
                continue
            if t == "use":
                k = self.use(i, end, ctx, test or pending)
                if pending and not test:
                    self._mark(self.test, i, k)
                pending = False
                i = k
                continue
            if t in MODIFIERS:
                i += 1
                if t == "pub" and i < end and toks[i] == "(":
                    i = match[i] + 1
                continue
            is_union = (t == "union" and i + 2 < end and is_ident(toks[i + 1])
                        and toks[i + 2] in ("{", "<"))
            if t in ITEM_KINDS or t in ("impl", "macro_rules") or is_union:
                if t == "const" and i + 1 < end and toks[i + 1] in ("fn", "unsafe", "async",
                                                                    "extern"):
                    i += 1
                    continue
                start, kind = i, t
                name_at = i + 2 if t == "macro_rules" else i + 1
                name = None
                if t != "impl" and name_at < end and is_ident(toks[name_at]):
                    name = toks[name_at]
                j = i + 1
                while j < end and toks[j] not in (";", "{", "}"):
                    j = match[j] + 1 if toks[j] in ("(", "[") and match[j] > j else j + 1
                item_test = test or pending
                if j < end and toks[j] == "{":
                    body_end = match[j] if match[j] > j else end
                    if kind == "mod" and name:
                        inner_ctx = ctx + (name,)
                        self.ctx_ranges.append((j, body_end, inner_ctx))
                        self.sf.inline_mods.append((inner_ctx, item_test))
                        self.module(j + 1, body_end, inner_ctx, item_test)
                    elif kind != "macro_rules":
                        self.body(j + 1, body_end, ctx, item_test)
                    item_end = body_end + 1
                else:
                    if kind == "mod" and name:
                        self.sf.mod_decls.append((ctx, name, item_test))
                    item_end = j + 1
                if name and name != "_" and kind not in ("impl", "mod"):
                    kind = "macro" if kind == "macro_rules" else kind
                    self.sf.defs.append(Def(name, kind, self.lines[name_at], ctx, item_test))
                if item_test and not test:
                    self._mark(self.test, start, item_end)
                pending = False
                i = item_end
                continue
            if (is_ident(t) and i + 2 < end and toks[i + 1] == "!"
                    and toks[i + 2] in ("(", "[", "{")):  # a macro call at module level
                k = match[i + 2]
                i = k + 1 if k > i else i + 3
                pending = False
                continue
            i += 1

    def _item_extent(self, i: int, end: int) -> int:
        """End (exclusive) of the statement, field, arm or item starting at i inside a body."""
        toks, match = self.toks, self.match
        while i < end and toks[i] == "#":
            attr = self._attribute(i, end)
            if not attr:
                break
            i = attr[0]
        while i < end:
            t = toks[i]
            if t in (";", ","):
                return i + 1
            if t in (")", "]", "}"):
                return i
            if t == "{" and match[i] > i:
                return match[i] + 1
            i = match[i] + 1 if t in ("(", "[") and match[i] > i else i + 1
        return end

    def body(self, i: int, end: int, ctx: tuple, test: bool) -> None:
        """Inside a function, impl, trait, struct or enum body: `use` and cfg(test) only."""
        toks = self.toks
        while i < end:
            t = toks[i]
            if t == "#":
                attr = self._attribute(i, end)
                if attr:
                    after, cfg_test, _ = attr
                    if cfg_test and not test:
                        e = self._item_extent(after, end)
                        self._mark(self.test, i, e)
                        self.body(after, e, ctx, True)
                        i = e
                    else:
                        i = after
                    continue
            if t == "use":
                i = self.use(i, end, ctx, test)
                continue
            i += 1

    def use(self, i: int, end: int, ctx: tuple, test: bool) -> int:
        toks = self.toks
        j = i + 1
        k = j
        while k < end and toks[k] != ";":
            k = self.match[k] + 1 if toks[k] == "{" and self.match[k] > k else k + 1
        self._mark(self.skip, i, min(k + 1, end))
        if j < k and toks[j] != "::":
            self._tree(j, k, (), ctx, test)
        return min(k + 1, end)

    def _tree(self, j: int, end: int, prefix: tuple, ctx: tuple, test: bool) -> int:
        toks = self.toks
        segs = prefix
        while j < end:
            t = toks[j]
            if t == "{":
                close = self.match[j] if self.match[j] > j else end
                k = j + 1
                while k < close:
                    k = self._tree(k, close, segs, ctx, test)
                    if k < close and toks[k] == ",":
                        k += 1
                return close + 1
            if t == "*":
                self.sf.uses.append(Use(ctx, segs, None, self.lines[j], test))
                return j + 1
            if is_ident(t) or t == "$crate":
                if j + 1 < end and toks[j + 1] == "::":
                    segs = segs + (t,)
                    j += 2
                    continue
                k = j + 1
                target = segs if t == "self" else segs + (t,)
                alias = target[-1] if target else None
                if k + 1 < end and toks[k] == "as":
                    alias = toks[k + 1]
                    k += 2
                if target and alias:
                    self.sf.uses.append(Use(ctx, target, alias, self.lines[j], test))
                return k
            return j + 1
        return j

    def inline_paths(self) -> None:
        toks, lines, skip, test = self.toks, self.lines, self.skip, self.test
        n = len(toks)
        i = 0
        while i < n - 2:
            t = toks[i]
            if (toks[i + 1] != "::" or skip[i] or (i > 0 and toks[i - 1] == "::")
                    or not (is_ident(t) or t == "$crate")):
                i += 1
                continue
            segs = [t]
            j = i + 1
            while j + 1 < n and toks[j] == "::" and (is_ident(toks[j + 1]) or toks[j + 1] in (
                    "super", "self")):
                segs.append(toks[j + 1])
                j += 2
            ctx = ()
            for s, e, inner in self.ctx_ranges:
                if s < i < e and len(inner) > len(ctx):
                    ctx = inner
            self.sf.paths.append(InlinePath(ctx, tuple(segs), lines[i], bool(test[i])))
            i = j


def parse_file(rel: str, text: str) -> SourceFile:
    sf = SourceFile(rel=rel, lines=text.count("\n") + (0 if not text or text.endswith("\n")
                                                        else 1))
    _Parser(sf, text).run()
    return sf
