//! Geometry diff of two output files of one kind (report JSON, STL, DXF, SVG, 3MF, STEP).
//!
//! Takes two paths and a tolerance (mm); gives a `Diff`: the largest geometric distance found
//! and every difference beyond the tolerance, in words. Files are parsed and compared as
//! geometry, never byte for byte, so that golden files survive platform rounding.

mod dxf;
mod json;
mod polyline;
mod step;
mod stl;
mod svg;
mod threemf;

use std::path::{Path, PathBuf};

/// The file kinds `compare` understands, by extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// report.json (`.json`).
    Report,
    /// A binary STL mesh (`.stl`).
    Stl,
    /// A DXF drawing (`.dxf`).
    Dxf,
    /// An SVG drawing (`.svg`, also the laser cut file `-cut.svg`).
    Svg,
    /// A 3MF package's mesh (`.3mf`).
    ThreeMf,
    /// A STEP file's solid (`.step`, `.stp`).
    Step,
}

impl Kind {
    /// The kind of `path` from its extension.
    pub fn of(path: &Path) -> Option<Kind> {
        match path.extension()?.to_str()?.to_ascii_lowercase().as_str() {
            "json" => Some(Kind::Report),
            "stl" => Some(Kind::Stl),
            "dxf" => Some(Kind::Dxf),
            "svg" => Some(Kind::Svg),
            "3mf" => Some(Kind::ThreeMf),
            "step" | "stp" => Some(Kind::Step),
            _ => None,
        }
    }
}

/// The outcome of a comparison.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Diff {
    /// Largest distance (mm) or number difference found, whether within tolerance or not.
    pub largest: f64,
    /// Differences beyond the tolerance, each in words.
    pub differences: Vec<String>,
}

impl Diff {
    /// True when nothing differs beyond the tolerance.
    pub fn within_tolerance(&self) -> bool {
        self.differences.is_empty()
    }

    fn note(&mut self, what: String) {
        self.differences.push(what);
    }

    fn distance(&mut self, d: f64) {
        if d > self.largest || d.is_nan() {
            self.largest = d;
        }
    }
}

/// Why two outputs could not be compared.
#[derive(Debug, thiserror::Error)]
pub enum DiffError {
    /// A file could not be read.
    #[error("{0}: cannot read")]
    Read(PathBuf, #[source] std::io::Error),
    /// A file is not valid for its kind (path, kind, parser message).
    #[error("{0}: not a valid {1} file: {2}")]
    Parse(PathBuf, &'static str, String),
    /// The two files are not of one known kind.
    #[error("{a} and {b} are not files of one known kind (.json, .stl, .dxf, .svg, .3mf, .step)")]
    Kinds {
        /// The first file.
        a: PathBuf,
        /// The second file.
        b: PathBuf,
    },
}

/// Compares `a` and `b` with tolerance `tol` (mm, or absolute for report numbers).
pub fn compare(a: &Path, b: &Path, tol: f64) -> Result<Diff, DiffError> {
    let kinds = (Kind::of(a), Kind::of(b));
    let kind = match kinds {
        (Some(x), Some(y)) if x == y => x,
        _ => {
            return Err(DiffError::Kinds {
                a: a.to_path_buf(),
                b: b.to_path_buf(),
            });
        }
    };
    match kind {
        Kind::Report => json::compare(a, b, tol),
        Kind::Stl => stl::compare(a, b, tol),
        Kind::Dxf => dxf::compare(a, b, tol),
        Kind::Svg => svg::compare(a, b, tol),
        Kind::ThreeMf => threemf::compare(a, b, tol),
        Kind::Step => step::compare(a, b, tol),
    }
}

/// True when `d` exceeds `tol`; NaN always does.
fn beyond(d: f64, tol: f64) -> bool {
    d.is_nan() || d > tol
}

/// A regular file of at most `input::DIFF_LIMIT` bytes (every kind reads its files here).
fn read(path: &Path) -> Result<Vec<u8>, DiffError> {
    use crate::spec::input::{DIFF_LIMIT, read_bounded};
    read_bounded(path, DIFF_LIMIT, "an output file")
        .map_err(|e| DiffError::Read(path.to_path_buf(), e))
}
