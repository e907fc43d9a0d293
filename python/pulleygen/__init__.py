"""pulleygen in Python: the same library as the `pulleygen` command, called in-process.

    >>> import pulleygen
    >>> report = pulleygen.check_file("configs/optimal.yaml")
    >>> report["e_peak"]          # the true length error of the exported outline, mm
    0.1134...

`check` and `check_file` return exactly what `pulleygen check --json` prints, as a dict
(millimetres and degrees, as in the files). A spec the library refuses raises `SpecError`
with the command's located message. The work runs with the GIL released, so threads of a
sweep run in parallel; the same spec gives the same report on every call.
"""

import json as _json

from ._pulleygen import SpecError, check_file_json, check_json

__all__ = ["SpecError", "check", "check_file"]


def check(text, file="spec.yaml", budget=True):
    """The report of spec `text` (YAML), as `pulleygen check --json FILE` gives it.

    `file` names the spec in the report and in error messages; `budget=False` leaves the
    tolerance Monte Carlo out (`--no-budget`).
    """
    return _json.loads(check_json(text, file, budget))


def check_file(path, budget=True):
    """The report of the spec file at `path`, as `pulleygen check --json PATH` gives it."""
    return _json.loads(check_file_json(str(path), budget))
