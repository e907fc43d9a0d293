//! The native half of the `pulleygen` Python package: the library's one pipeline
//! (`jobs::Checkable`: a pulley spec's `Job` or a spool spec's `SpoolJob`), called in-process
//! with the GIL released.
//!
//! Takes spec text (or a path) from Python; gives `check --json`'s report as JSON text, which
//! `pulleygen/__init__.py` turns into a dict, or raises `pulleygen.SpecError` with the CLI's
//! located message (file, line, column, field, value, what was expected).

use pulleygen::jobs::Checkable;
use pulleygen::spec;
use pyo3::create_exception;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use std::path::Path;

create_exception!(
    _pulleygen,
    SpecError,
    PyValueError,
    "A spec the library refuses; the message is the CLI's, located in the file."
);

/// The report of an analysed spec, or why there is none.
enum Answer {
    Report(Vec<u8>),
    Refused(String),
    Failed(String),
}

fn report(loaded: Result<Checkable, spec::SpecError>, budget: bool) -> Answer {
    let job = match loaded {
        Ok(Checkable::Pulley(job)) => job,
        Ok(Checkable::Spool(spool)) => return Answer::Report(spool.report()),
        Err(e) => return Answer::Refused(e.to_string()),
    };
    if !budget {
        job.skip_budget();
    }
    match job.report() {
        Ok(bytes) => Answer::Report(bytes),
        Err(e) => Answer::Failed(format!("{e:#}")),
    }
}

fn into_py(answer: Answer) -> PyResult<String> {
    match answer {
        Answer::Report(bytes) => {
            String::from_utf8(bytes).map_err(|e| PyRuntimeError::new_err(e.to_string()))
        }
        Answer::Refused(message) => Err(SpecError::new_err(message)),
        Answer::Failed(message) => Err(PyRuntimeError::new_err(message)),
    }
}

/// `check --json` of spec `text` named `file` (errors name it), as JSON text.
#[pyfunction]
#[pyo3(signature = (text, file = "spec.yaml", budget = true))]
fn check_json(py: Python<'_>, text: &str, file: &str, budget: bool) -> PyResult<String> {
    let (text, file) = (text.to_owned(), file.to_owned());
    into_py(py.detach(move || report(Checkable::load_text(&text, Path::new(&file)), budget)))
}

/// `check --json PATH`, as JSON text.
#[pyfunction]
#[pyo3(signature = (path, budget = true))]
fn check_file_json(py: Python<'_>, path: &str, budget: bool) -> PyResult<String> {
    let path = path.to_owned();
    into_py(py.detach(move || report(Checkable::load(Path::new(&path)), budget)))
}

#[pymodule]
fn _pulleygen(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(check_json, m)?)?;
    m.add_function(wrap_pyfunction!(check_file_json, m)?)?;
    m.add("SpecError", m.py().get_type::<SpecError>())?;
    Ok(())
}
