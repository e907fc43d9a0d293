#!/usr/bin/env python3
"""Self-test of check_architecture.py on synthetic trees: a clean tree passes, and each rule
(upward edge, same-layer edge, unlisted module, circle, duplicate type, long file) fails on a
tree made to break it. Run: python3 scripts/test_check_architecture.py"""

import subprocess
import sys
import tempfile
import textwrap
import unittest
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import check_architecture as ca  # noqa: E402

LAYERS = """\
# Layers

```layers
low        points
mid        things made of points
high       the top
```
"""

CLEAN = {
    "ARCHITECTURE.md": LAYERS,
    "src/lib.rs": "//! root\npub mod low;\npub mod mid;\npub mod high;\npub use mid::Thing;\n",
    "src/main.rs": "mod cli;\nmod commands;\nfn main() { commands::run(); }\n",
    "src/cli.rs": "pub struct Cli;\n",
    # The binary's circles and type names are checked too.
    "src/commands/mod.rs": "mod run;\npub use run::run;\npub struct Outcome;\n",
    "src/commands/run.rs": "use pulleygen::high::a::A;\npub fn run() {}\n",
    "src/low/mod.rs": """\
        mod point;
        pub use point::Point;
        pub(crate) fn helper() {}
        """,
    # Paths in comments, strings, raw strings and test modules do not count; lifetimes and
    # char literals do not confuse the lexer.
    "src/low/point.rs": """\
        //! use crate::high::a::A;
        use super::helper;
        /* nested /* crate::high::a::A */ still a comment crate::mid::Thing */
        pub struct Point;
        const S: &str = "use crate::high::a::A; crate::mid::Thing";
        const R: &str = r#"crate::high::a::A "quoted" "#;
        const Q: char = '"';
        const B: &[u8] = b"crate::mid::Thing";
        pub fn f<'a>(x: &'a str) -> &'a str {
            helper();
            let _ = ('\\'', '{', Q);
            x
        }
        #[cfg(test)]
        mod tests {
            use crate::high::a::A;
            struct Point;
            #[test]
            fn t() { let _ = crate::mid::Thing(super::Point); }
        }
        """,
    "src/mid.rs": """\
        use crate::low::{self, point::{Point as P}};
        pub struct Thing(pub P);
        pub fn g() {
            low::helper();
        }
        """,
    "src/high/mod.rs": "pub mod a;\nmod b;\n",
    "src/high/a.rs": """\
        use super::b::B;
        pub struct A(B);
        """,
    "src/high/b.rs": """\
        pub struct B;
        pub fn make() -> crate::mid::Thing {
            crate::mid::Thing(crate::low::Point)
        }
        """,
}
CLEAN = {rel: textwrap.dedent(text) for rel, text in CLEAN.items()}


def write_tree(root: Path, files: dict) -> None:
    for rel, text in files.items():
        p = root / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text, encoding="utf-8")


def padded(text: str, lines: int) -> str:
    return text + "// pad\n" * (lines - text.count("\n"))


class Tree(unittest.TestCase):
    def run_checker(self, files: dict, *args: str) -> tuple[int, str]:
        with tempfile.TemporaryDirectory() as d:
            write_tree(Path(d), files)
            for extra in args:
                if extra.startswith("--map="):
                    (Path(d) / "map.txt").write_text(extra[6:].replace(";", "\n"))
            argv = [a if not a.startswith("--map=") else f"--map={d}/map.txt" for a in args]
            p = subprocess.run([sys.executable, str(HERE / "check_architecture.py"),
                                "--root", d, *argv], capture_output=True, text=True)
            return p.returncode, p.stdout.replace(d + "/", "")

    def changed(self, edits: dict) -> dict:
        return {**CLEAN, **edits}

    def test_clean_tree_passes(self):
        code, out = self.run_checker(CLEAN)
        self.assertEqual(code, 0, out)
        self.assertIn("0 unlisted modules, 0 layer edges, 0 circles, 0 duplicate type names, "
                      "0 long files", out)

    def test_clean_tree_edges(self):
        with tempfile.TemporaryDirectory() as d:
            write_tree(Path(d), CLEAN)
            crates = ca.Crates(Path(d), with_tests=False)
            got = {(e.src, e.dst, e.item) for e in crates.edges() if crates.counted(e)}
        self.assertEqual(got, {
            ("src/low/point.rs", "src/low/mod.rs", "helper"),  # a child uses its parent
            ("src/mid.rs", "src/low/point.rs", "Point"),  # nested group, `as`
            ("src/mid.rs", "src/low/mod.rs", "helper"),  # through `use crate::low::{self}`
            ("src/high/a.rs", "src/high/b.rs", "B"),
            ("src/high/b.rs", "src/mid.rs", "Thing"),  # inline path
            ("src/high/b.rs", "src/low/point.rs", "Point"),  # through low's re-export
        })

    def test_tests_counted_on_request(self):
        with tempfile.TemporaryDirectory() as d:
            write_tree(Path(d), CLEAN)
            crates = ca.Crates(Path(d), with_tests=True)
            got = {(e.src, e.dst, e.item) for e in crates.edges() if crates.counted(e)}
        self.assertIn(("src/low/point.rs", "src/high/a.rs", "A"), got)
        self.assertIn(("src/low/point.rs", "src/mid.rs", "Thing"), got)

    def test_upward_use_fails(self):
        files = self.changed({"src/low/point.rs": CLEAN["src/low/point.rs"]
                             + "use crate::mid::Thing;\n"})
        code, out = self.run_checker(files)
        self.assertEqual(code, 1, out)
        self.assertIn("low (0) -> mid (1), up: 1", out)
        self.assertIn("src/low/point.rs:21 -> src/mid.rs  crate::mid::Thing  "
                      "[struct Thing at src/mid.rs:2]", out)

    def test_upward_inline_super_path_fails(self):
        files = self.changed({"src/low/mod.rs": CLEAN["src/low/mod.rs"]
                             + "fn up() { let _ = super::high::a::A; }\n"})
        code, out = self.run_checker(files)
        self.assertEqual(code, 1, out)
        self.assertIn("src/low/mod.rs:4 -> src/high/a.rs  super::high::a::A", out)

    def test_same_layer_fails(self):
        files = self.changed({"ARCHITECTURE.md": LAYERS.replace("mid ", "mid,side "),
                             "src/lib.rs": CLEAN["src/lib.rs"] + "pub mod side;\n",
                             "src/side.rs": "pub fn s() -> crate::mid::Thing { todo!() }\n"})
        code, out = self.run_checker(files)
        self.assertEqual(code, 1, out)
        self.assertIn("side (1) -> mid (1), same layer: 1", out)

    def test_unlisted_module_fails(self):
        files = self.changed({"src/lib.rs": CLEAN["src/lib.rs"] + "pub mod extra;\n",
                             "src/extra.rs": "pub fn e() {}\n"})
        code, out = self.run_checker(files)
        self.assertEqual(code, 1, out)
        self.assertIn("extra: 1 files: src/extra.rs", out)

    def test_circle_fails(self):
        files = self.changed({"src/high/b.rs": CLEAN["src/high/b.rs"]
                             + "pub fn back(_: super::a::A) {}\n"})
        code, out = self.run_checker(files)
        self.assertEqual(code, 1, out)
        self.assertIn("circle 1: 2 files; shortest through src/high/a.rs: "
                      "src/high/a.rs -> src/high/b.rs -> src/high/a.rs", out)

    def test_circle_in_binary_fails(self):
        files = self.changed({"src/commands/run.rs": CLEAN["src/commands/run.rs"]
                             + "fn up() -> super::Thing { super::Thing }\n",
                             "src/commands/mod.rs": CLEAN["src/commands/mod.rs"]
                             + "fn t() { crate::cli::Cli; }\n"})
        code, out = self.run_checker(files)
        self.assertEqual(code, 0, out)  # mod.rs → run.rs is containment: no circle
        files["src/cli.rs"] = "pub struct Cli;\nfn c() { crate::commands::run(); }\n"
        files["src/commands/mod.rs"] += "fn u() { crate::cli::Cli; }\n"
        code, out = self.run_checker(files)
        self.assertEqual(code, 1, out)
        self.assertIn("src/cli.rs -> src/commands/run.rs", out)

    def test_binary_reusing_a_library_type_name_fails(self):
        files = self.changed({"src/cli.rs": "pub struct Cli;\npub struct Point;\n"})
        code, out = self.run_checker(files)
        self.assertEqual(code, 1, out)
        self.assertIn("Point: src/cli.rs:2 struct, src/low/point.rs:4 struct", out)

    def test_duplicate_type_fails(self):
        files = self.changed({"src/high/b.rs": CLEAN["src/high/b.rs"] + "pub type Point = u8;\n"})
        code, out = self.run_checker(files)
        self.assertEqual(code, 1, out)
        self.assertIn("Point: src/high/b.rs:5 type, src/low/point.rs:4 struct", out)

    def test_long_file_fails(self):
        code, out = self.run_checker(self.changed({"src/high/b.rs": padded(
            CLEAN["src/high/b.rs"], 650)}))
        self.assertEqual(code, 0, out)
        code, out = self.run_checker(self.changed({"src/high/b.rs": padded(
            CLEAN["src/high/b.rs"], 651)}))
        self.assertEqual(code, 1, out)
        self.assertIn("src/high/b.rs: 651 lines", out)

    def test_report_exits_zero(self):
        files = self.changed({"src/high/b.rs": CLEAN["src/high/b.rs"] + "pub type Point = u8;\n"})
        code, out = self.run_checker(files, "--report")
        self.assertEqual(code, 0, out)
        self.assertIn("1 duplicate type names", out)

    def test_map_moves_files(self):
        code, out = self.run_checker(CLEAN, "--map=src/low/point.rs high  # planned move")
        self.assertEqual(code, 1, out)
        self.assertIn("src/mid.rs:1 -> src/low/point.rs  crate::low::point::Point", out)
        code, out = self.run_checker(CLEAN, "--map=src/low/* nowhere")
        self.assertIn("nowhere: 2 files", out)


if __name__ == "__main__":
    unittest.main()
