"""pulleygen's Python module against the command: the same report for every pulley config, and
the same located message for every bad spec.

Run from the repository root, with the module installed (`pip install ./python`) and the
binary built: `PULLEYGEN_BIN=target/release/pulleygen pytest python/tests`.
"""

import json
import os
import pathlib
import subprocess
import threading

import pytest

import pulleygen

ROOT = pathlib.Path(__file__).resolve().parents[2]
BINARY = os.environ.get("PULLEYGEN_BIN", str(ROOT / "target" / "release" / "pulleygen"))


def cli(*args):
    return subprocess.run([BINARY, *args], cwd=ROOT, capture_output=True, text=True)


def pulley_configs():
    """configs/*.yaml and the spool specs of configs/laws/: what `check` takes (it exits 0 or 1;
    a search or robot file exits 2)."""
    out = []
    paths = sorted((ROOT / "configs").glob("*.yaml")) + sorted((ROOT / "configs" / "laws").glob("*.yaml"))
    for path in paths:
        text = path.read_text()
        if "\nsearch:" in text or "\nrobot:" in text or text.startswith(("search:", "robot:")):
            continue
        out.append(path.relative_to(ROOT).as_posix())
    return out


@pytest.mark.parametrize("config", pulley_configs())
def test_check_is_check_json(config):
    """`check(text, file)` and `check_file(path)` give `check --json`'s report, value for value
    (JSON numbers parse to the same floats: the texts are the same bytes)."""
    run = cli("check", "--json", config)
    assert run.returncode in (0, 1), run.stderr
    expected = json.loads(run.stdout)
    text = (ROOT / config).read_text()
    assert pulleygen.check(text, file=config) == expected
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        assert pulleygen.check_file(config) == expected
    finally:
        os.chdir(cwd)


def bad_specs():
    return sorted(
        p.relative_to(ROOT).as_posix()
        for folder in ("bad", "bad-laws")
        for p in (ROOT / "tests" / folder).glob("*.yaml")
    )


@pytest.mark.parametrize("spec", bad_specs())
def test_a_bad_spec_raises_the_commands_message(spec):
    """The exception's message is what the command prints after `pulleygen: error: `."""
    run = cli("check", spec)
    assert run.returncode == 2, run.stdout
    message = run.stderr.strip()
    prefix = "pulleygen: error: "
    assert message.startswith(prefix), message
    with pytest.raises(pulleygen.SpecError) as raised:
        pulleygen.check((ROOT / spec).read_text(), file=spec, budget=False)
    assert str(raised.value) == message[len(prefix):]
    assert isinstance(raised.value, ValueError)


def test_the_gil_is_released_while_it_works():
    """While a check with its tolerance Monte Carlo (about a second) runs on one thread, this one
    keeps running Python: a native call that held the GIL would stop it until the call returned.
    Two threads' reports of one spec are the same."""
    text = (ROOT / "configs" / "optimal.yaml").read_text()
    results = []
    worker = threading.Thread(target=lambda: results.append(pulleygen.check(text)))
    worker.start()
    spins = 0
    while worker.is_alive():
        spins += 1
    worker.join()
    assert spins > 10_000, spins
    assert results[0] == pulleygen.check(text) and results[0]["status"] == "satisfied"
