//! Every pulleygen command shown in README.md and docs/*.md runs, exits as the page says and,
//! where the page shows its output, prints exactly that.
//!
//! What is read: fenced code blocks tagged `sh`, `bash`, `console` or `shell`. A block whose first
//! line starts with `$ ` is a transcript: each `$ ` line is a command and the lines up to the next
//! one are its output (stdout, then stderr), compared line by line after trimming trailing blanks.
//! Any other shell block is a script: every line is a command (a line ending in `\` continues on
//! the next). A block with another tag or none must not hold a command (a line starting with
//! `$ `, `pulleygen ` or `cargo run`): tag it `sh`.
//!
//! What is run: `pulleygen ARGS` and `cargo run --release -- ARGS`, as
//! `env!("CARGO_BIN_EXE_pulleygen") ARGS` with `PULLEYGEN_PROGRESS=off` (a search's progress
//! lines depend on the machine's speed). Each page gets a fresh temporary folder holding a copy of
//! configs/ and of each tests/<folder>/ its commands name, and runs its commands there in page
//! order, so `out/` (the default output folder) and any `-o` path land in that folder, and a
//! later command may read what an earlier one wrote (the measured page's run.csv). Absolute paths
//! and `..` are refused. A trailing comment `# exit N` sets the expected exit code (0 otherwise);
//! other comments are ignored. `serve` runs until stopped: it gets `--port 0` when the line gives
//! no port, its first line is awaited and compared with the port number masked, then it is killed.
//!
//! Shell lines that are not run, and why (SKIPPED): `cargo test` (the suite itself), `cargo bench`
//! (minutes of timing), `cargo run --release --example` (print-only examples, a separate build),
//! `cargo install --path .` (a second release build, into the user's ~/.cargo/bin).
//! Any other shell line fails the test, so the list cannot grow unnoticed.
//!
//! A second test checks that every relative link and `#anchor` between the pages resolves.

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// Prefixes of shell lines that are not run (see the module doc for why).
const SKIPPED: &[&str] = &[
    "cargo test",
    "cargo bench",
    "cargo run --release --example",
    "cargo install --path .",
];

const SHELL_TAGS: &[&str] = &["sh", "bash", "console", "shell"];

/// How long `serve` may take to print its address.
const SERVE_START: Duration = Duration::from_secs(60);

/// One pulleygen command of a page.
#[derive(Debug)]
struct Shown {
    /// `page:line` of the command.
    at: String,
    args: Vec<String>,
    exit: i32,
    /// The output a transcript shows, if any.
    output: Option<Vec<String>>,
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// README.md, then docs/*.md in name order.
fn pages() -> Vec<PathBuf> {
    let mut docs: Vec<PathBuf> = std::fs::read_dir(root().join("docs"))
        .expect("docs/ exists")
        .map(|e| e.expect("docs/ entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    docs.sort();
    let mut all = vec![root().join("README.md")];
    all.extend(docs);
    all
}

/// The fenced blocks of a page: (tag, line number of the first content line, lines).
fn blocks(text: &str) -> Vec<(String, usize, Vec<&str>)> {
    let mut out = Vec::new();
    let mut open: Option<(String, usize, Vec<&str>)> = None;
    for (i, line) in text.lines().enumerate() {
        let fence = line.trim_start().strip_prefix("```");
        match (&mut open, fence) {
            (None, Some(info)) => {
                let tag = info.split_whitespace().next().unwrap_or("").to_string();
                open = Some((tag, i + 2, Vec::new()));
            }
            (Some(_), Some(_)) => out.push(open.take().expect("open block")),
            (Some((_, _, lines)), None) => lines.push(line),
            (None, None) => {}
        }
    }
    assert!(open.is_none(), "a fenced block is not closed");
    out
}

/// Splits a shell line into words: '…' and "…" quoting, `\` escapes, a `#` comment. Returns the
/// words and the comment. Pipes, redirections, `;`, `&` and substitutions are refused.
fn words(line: &str) -> Result<(Vec<String>, Option<String>), String> {
    let mut words = Vec::new();
    let mut word: Option<String> = None;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            ' ' | '\t' => words.extend(word.take()),
            '#' if word.is_none() => return Ok((words, Some(chars.collect::<String>()))),
            '\'' => {
                let w = word.get_or_insert_with(String::new);
                loop {
                    match chars.next() {
                        Some('\'') => break,
                        Some(c) => w.push(c),
                        None => return Err("unclosed '".into()),
                    }
                }
            }
            '"' => {
                let w = word.get_or_insert_with(String::new);
                loop {
                    match chars.next() {
                        Some('"') => break,
                        Some('\\') => w.extend(chars.next()),
                        Some('$' | '`') => return Err("substitution in \"…\"".into()),
                        Some(c) => w.push(c),
                        None => return Err("unclosed \"".into()),
                    }
                }
            }
            '\\' => word.get_or_insert_with(String::new).extend(chars.next()),
            '|' | '>' | '<' | ';' | '&' | '$' | '`' | '*' | '?' => {
                return Err(format!("`{c}`: not a plain command"));
            }
            c => word.get_or_insert_with(String::new).push(c),
        }
    }
    words.extend(word);
    Ok((words, None))
}

/// The pulleygen arguments of a command line, `None` for a skipped line; Err for anything else.
fn tool_args(words: &[String], line: &str) -> Result<Option<Vec<String>>, String> {
    let w: Vec<&str> = words.iter().map(String::as_str).collect();
    match w.as_slice() {
        ["pulleygen", rest @ ..] => Ok(Some(rest.iter().map(|s| s.to_string()).collect())),
        ["cargo", "run", "--release", "--", rest @ ..] => {
            Ok(Some(rest.iter().map(|s| s.to_string()).collect()))
        }
        _ if SKIPPED.iter().any(|p| line.starts_with(p)) => Ok(None),
        _ => Err(format!(
            "not a pulleygen command and not a skipped kind: {line:?} (write `pulleygen ARGS` or \
             `cargo run --release -- ARGS`, or add the kind to SKIPPED with a reason)"
        )),
    }
}

/// The expected exit code from a `# exit N` comment.
fn exit_of(comment: Option<&str>) -> Result<i32, String> {
    let Some(c) = comment.map(str::trim) else {
        return Ok(0);
    };
    match c.strip_prefix("exit ") {
        Some(rest) => {
            let n = rest.split_whitespace().next().unwrap_or("");
            n.parse().map_err(|_| format!("`# exit {n}`: not a number"))
        }
        None => Ok(0),
    }
}

/// Joins `\` continuations: (line number, text) of each logical line.
fn logical_lines(first: usize, lines: &[&str]) -> Vec<(usize, String)> {
    let mut out: Vec<(usize, String)> = Vec::new();
    let mut pending: Option<(usize, String)> = None;
    for (i, line) in lines.iter().enumerate() {
        let (n, mut text) = pending.take().unwrap_or((first + i, String::new()));
        match line.trim_end().strip_suffix('\\') {
            Some(head) => {
                text.push_str(head);
                text.push(' ');
                pending = Some((n, text));
            }
            None => {
                text.push_str(line);
                out.push((n, text));
            }
        }
    }
    out.extend(pending);
    out
}

/// The commands of one page, in order, and every line the rules refuse.
fn shown(page: &Path) -> (Vec<Shown>, Vec<String>) {
    let name = page
        .strip_prefix(root())
        .unwrap_or(page)
        .display()
        .to_string();
    let text = std::fs::read_to_string(page).expect("page reads");
    let (mut cmds, mut errors) = (Vec::new(), Vec::new());
    for (tag, first, lines) in blocks(&text) {
        if !SHELL_TAGS.contains(&tag.as_str()) {
            for (i, line) in lines.iter().enumerate() {
                let l = line.trim_start();
                if l.starts_with("$ ") || l.starts_with("pulleygen ") || l.starts_with("cargo run")
                {
                    errors.push(format!(
                        "{name}:{}: a command in a ```{tag} block: tag it sh",
                        first + i
                    ));
                }
            }
            continue;
        }
        let transcript = lines
            .iter()
            .find(|l| !l.trim().is_empty())
            .is_some_and(|l| l.starts_with("$ "));
        let mut lines = logical_lines(first, &lines).into_iter().peekable();
        while let Some((n, text)) = lines.next() {
            let at = format!("{name}:{n}");
            let line = match (transcript, text.strip_prefix("$ ")) {
                (true, Some(cmd)) => cmd.trim().to_string(),
                (true, None) if text.trim().is_empty() => continue,
                (true, None) => {
                    errors.push(format!(
                        "{at}: output before the transcript's first `$ ` line"
                    ));
                    continue;
                }
                (false, _) => text.trim().to_string(),
            };
            let output: Option<Vec<String>> = transcript.then(|| {
                let mut out = Vec::new();
                while let Some((_, l)) = lines.next_if(|(_, l)| !l.starts_with("$ ")) {
                    out.push(l.trim_end().to_string());
                }
                while out.last().is_some_and(|l| l.is_empty()) {
                    out.pop();
                }
                out
            });
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let parsed = words(&line).and_then(|(w, comment)| {
                let args = tool_args(&w, &line)?;
                let exit = exit_of(comment.as_deref())?;
                if let Some(a) = args
                    .iter()
                    .flatten()
                    .find(|a| a.starts_with('/') || a.contains(".."))
                {
                    return Err(format!(
                        "{a:?}: absolute paths and `..` would leave the page's folder"
                    ));
                }
                Ok(args.map(|args| Shown {
                    at: at.clone(),
                    args,
                    exit,
                    output: output.filter(|o| !o.is_empty()),
                }))
            });
            match parsed {
                Ok(Some(cmd)) => cmds.push(cmd),
                Ok(None) => {}
                Err(e) => errors.push(format!("{at}: {e}")),
            }
        }
    }
    (cmds, errors)
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).expect("create dir");
    for entry in std::fs::read_dir(from).expect("read dir") {
        let entry = entry.expect("dir entry");
        let target = to.join(entry.file_name());
        if entry.file_type().expect("file type").is_dir() {
            copy_dir(&entry.path(), &target);
        } else {
            std::fs::copy(entry.path(), &target).expect("copy");
        }
    }
}

/// A folder with configs/ and the tests/<folder>/ fixtures the commands name.
fn workspace(cmds: &[Shown]) -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("temp dir");
    copy_dir(&root().join("configs"), &dir.path().join("configs"));
    let mut fixtures: Vec<&str> = cmds
        .iter()
        .flat_map(|c| &c.args)
        .filter_map(|a| a.strip_prefix("tests/"))
        .filter_map(|rest| rest.split('/').next())
        .collect();
    fixtures.sort();
    fixtures.dedup();
    for f in fixtures {
        let from = root().join("tests").join(f);
        if from.is_dir() {
            copy_dir(&from, &dir.path().join("tests").join(f));
        }
    }
    dir
}

/// `serve`'s address with its port masked, so a free port compares equal to the page's.
fn mask_port(line: &str) -> String {
    let Some(i) = line.find("127.0.0.1:") else {
        return line.to_string();
    };
    let (head, tail) = line.split_at(i + "127.0.0.1:".len());
    let digits = tail.chars().take_while(char::is_ascii_digit).count();
    format!("{head}PORT{}", &tail[digits..])
}

/// Runs one command in `dir`: (exit code, output lines).
fn run(dir: &Path, cmd: &Shown) -> Result<(i32, Vec<String>), String> {
    let mut args = cmd.args.clone();
    let serve = args.first().is_some_and(|a| a == "serve");
    if serve
        && !args
            .iter()
            .any(|a| a == "--port" || a.starts_with("--port="))
    {
        args.extend(["--port".to_string(), "0".to_string()]);
    }
    let mut command = Command::new(env!("CARGO_BIN_EXE_pulleygen"));
    // The pages show a search's summary, not its progress lines (docs/search.md#progress).
    command
        .args(&args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .env("PULLEYGEN_PROGRESS", "off");
    if serve {
        return run_serve(command);
    }
    let o = command
        .output()
        .map_err(|e| format!("the binary does not start: {e}"))?;
    let mut text = String::from_utf8_lossy(&o.stdout).into_owned();
    text.push_str(&String::from_utf8_lossy(&o.stderr));
    let lines = text.lines().map(|l| l.trim_end().to_string()).collect();
    Ok((o.status.code().unwrap_or(-1), lines))
}

/// Starts `serve`, takes its first line, stops it. Exit 0 means it started and printed a line.
fn run_serve(mut command: Command) -> Result<(i32, Vec<String>), String> {
    let mut child = command
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("the binary does not start: {e}"))?;
    let stdout = child.stdout.take().expect("piped stdout");
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let mut line = String::new();
        let read = BufReader::new(stdout).read_line(&mut line);
        let _ = tx.send(read.map(|n| (n > 0).then_some(line)));
    });
    let first = rx.recv_timeout(SERVE_START);
    match first {
        Ok(Ok(Some(line))) => {
            child
                .kill()
                .map_err(|e| format!("serve does not stop: {e}"))?;
            child
                .wait()
                .map_err(|e| format!("serve does not stop: {e}"))?;
            Ok((0, vec![mask_port(line.trim_end())]))
        }
        Ok(_) => {
            // It ended without a line: report its exit and its error output.
            let o = child.wait_with_output().map_err(|e| e.to_string())?;
            let err = String::from_utf8_lossy(&o.stderr);
            Ok((
                o.status.code().unwrap_or(-1),
                err.lines().map(str::to_string).collect(),
            ))
        }
        Err(_) => {
            let _ = child.kill();
            let _ = child.wait();
            Err(format!("serve printed nothing within {SERVE_START:?}"))
        }
    }
}

/// The first difference between shown and printed output, if any.
fn compare(shown: &[String], printed: &[String]) -> Option<String> {
    let n = shown.len().max(printed.len());
    (0..n).find_map(|i| {
        let (s, p) = (shown.get(i), printed.get(i));
        (s != p).then(|| {
            format!(
                "output line {}: the page shows {:?}, the command prints {:?} ({} lines shown, {} printed)",
                i + 1,
                s.map_or("<nothing>", String::as_str),
                p.map_or("<nothing>", String::as_str),
                shown.len(),
                printed.len()
            )
        })
    })
}

#[test]
fn every_command_in_the_docs_runs_as_shown() {
    let (mut findings, mut total) = (Vec::new(), 0usize);
    let mut readme_has = (false, false);
    for page in pages() {
        let (cmds, errors) = shown(&page);
        findings.extend(errors);
        if page.ends_with("README.md") {
            let has = |a: &[&str]| cmds.iter().any(|c| c.args == a);
            readme_has = (
                has(&["build", "configs/optimal.yaml"]),
                has(&["check", "configs/optimal.yaml"]),
            );
        }
        if cmds.is_empty() {
            continue;
        }
        let dir = workspace(&cmds);
        for cmd in &cmds {
            total += 1;
            let start = Instant::now();
            let result = run(dir.path(), cmd);
            eprintln!(
                "{:>7.2} s  {}  pulleygen {}",
                start.elapsed().as_secs_f64(),
                cmd.at,
                cmd.args.join(" ")
            );
            let (code, printed) = match result {
                Ok(r) => r,
                Err(e) => {
                    findings.push(format!("{}: {e}", cmd.at));
                    continue;
                }
            };
            if code != cmd.exit {
                let tail: Vec<&String> = printed.iter().rev().take(5).rev().collect();
                findings.push(format!(
                    "{}: exit {code}, the page implies {}; last lines: {tail:?}",
                    cmd.at, cmd.exit
                ));
            }
            if let Some(shown) = &cmd.output {
                let shown: Vec<String> = if cmd.args[0] == "serve" {
                    shown.iter().map(|l| mask_port(l)).collect()
                } else {
                    shown.clone()
                };
                if let Some(diff) = compare(&shown, &printed) {
                    findings.push(format!("{}: {diff}", cmd.at));
                }
            }
        }
    }
    assert!(
        readme_has.0 && readme_has.1,
        "README.md must show `cargo run --release -- build configs/optimal.yaml` and the check of it"
    );
    assert!(
        findings.is_empty(),
        "{} of the docs' commands are not as shown:\n{}",
        findings.len(),
        findings.join("\n")
    );
    eprintln!("{total} commands ran as shown");
}

#[test]
fn the_shell_reader_splits_and_refuses() {
    let (w, c) =
        words("pulleygen simulate-run a.yaml --perturb 'p=+0.2,-0.1;q=1' -o run.csv  # exit 2")
            .expect("plain");
    assert_eq!(
        w,
        [
            "pulleygen",
            "simulate-run",
            "a.yaml",
            "--perturb",
            "p=+0.2,-0.1;q=1",
            "-o",
            "run.csv"
        ]
    );
    assert_eq!(exit_of(c.as_deref()), Ok(2));
    assert_eq!(exit_of(Some(" writes out/arm3/")), Ok(0));
    assert!(words("pulleygen check a.yaml | head").is_err());
    assert!(words("pulleygen check a.yaml > x").is_err());
    assert!(words("pulleygen check $HOME/a.yaml").is_err());
    let lines = logical_lines(10, &["pulleygen a \\", "   b  # c", "pulleygen d"]);
    assert_eq!(
        lines,
        [
            (10, "pulleygen a     b  # c".to_string()),
            (12, "pulleygen d".to_string())
        ]
    );
    assert_eq!(
        mask_port("pulleygen serve: http://127.0.0.1:35603/ (Ctrl-C stops)"),
        "pulleygen serve: http://127.0.0.1:PORT/ (Ctrl-C stops)"
    );
    assert!(tool_args(&["ls".to_string()], "ls").is_err());
    assert_eq!(
        tool_args(
            &["cargo".into(), "bench".into()],
            "cargo bench --bench solve"
        ),
        Ok(None)
    );
    assert_eq!(
        compare(&["a".into()], &["a".into(), "b".into()]).map(|d| d.starts_with("output line 2")),
        Some(true)
    );
}

/// GitHub's anchor of a heading: lower case, backticks and punctuation dropped, spaces to `-`.
fn anchor(heading: &str) -> String {
    heading
        .trim()
        .chars()
        .filter(|c| c.is_alphanumeric() || matches!(c, ' ' | '-' | '_'))
        .flat_map(char::to_lowercase)
        .map(|c| if c == ' ' { '-' } else { c })
        .collect()
}

/// The page's lines outside fenced blocks, with their line numbers.
fn prose(text: &str) -> Vec<(usize, &str)> {
    let mut fenced = false;
    text.lines()
        .enumerate()
        .filter(|(_, l)| {
            if l.trim_start().starts_with("```") {
                fenced = !fenced;
                return false;
            }
            !fenced
        })
        .map(|(i, l)| (i + 1, l))
        .collect()
}

fn anchors(text: &str) -> Vec<String> {
    prose(text)
        .into_iter()
        .filter_map(|(_, l)| l.strip_prefix('#'))
        .map(|h| anchor(h.trim_start_matches('#')))
        .collect()
}

/// The targets of `[text](target)` and `![alt](target)` in a line.
fn link_targets(line: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let mut rest = line;
    while let Some(i) = rest.find("](") {
        let tail = &rest[i + 2..];
        let Some(end) = tail.find(')') else { break };
        out.push(&tail[..end]);
        rest = &tail[end..];
    }
    out
}

#[test]
fn every_link_between_the_pages_resolves() {
    let mut broken = Vec::new();
    for page in pages() {
        let name = page
            .strip_prefix(root())
            .unwrap_or(&page)
            .display()
            .to_string();
        let text = std::fs::read_to_string(&page).expect("page reads");
        let dir = page.parent().expect("page folder");
        for (n, line) in prose(&text) {
            for target in link_targets(line) {
                if target.contains("://") || target.starts_with("mailto:") {
                    continue;
                }
                let (path, frag) = target.split_once('#').unwrap_or((target, ""));
                let file = if path.is_empty() {
                    page.clone()
                } else {
                    dir.join(path)
                };
                if !file.exists() {
                    broken.push(format!("{name}:{n}: {target}: no such file"));
                    continue;
                }
                if !frag.is_empty() && file.extension().is_some_and(|e| e == "md") {
                    let target_text = std::fs::read_to_string(&file).expect("target reads");
                    if !anchors(&target_text).iter().any(|a| a == frag) {
                        broken.push(format!("{name}:{n}: {target}: no heading with that anchor"));
                    }
                }
            }
        }
    }
    assert!(broken.is_empty(), "broken links:\n{}", broken.join("\n"));
    assert_eq!(
        anchor("Two methods — `solver.method: paper | envelope`"),
        "two-methods--solvermethod-paper--envelope"
    );
    assert_eq!(
        anchor("The spec (format version 1)"),
        "the-spec-format-version-1"
    );
}
