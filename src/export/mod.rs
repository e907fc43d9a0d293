//! Serialisers of finished results: each takes validated data and a writer, no geometry here.
//!
//! Layout: one module per output of `build` (`dxf` the plates, `stl` the solid, `svg` the
//! drawing, `report` report.json, `threemf` the solid for slicers, `step` the solid for CAD, `cut_svg` the plates as a
//! laser cut SVG), `search` for the outputs of `optimize`, and `outputs`, the
//! list of what each command writes. `write_atomic` puts a file in place only once it is
//! complete (temporary file + rename), so a killed process leaves the old file or none.
//! Numbers are formatted by `geom::format` (fixed decimals, −0 as 0).

pub mod csv;
pub mod cut_svg;
pub mod dxf;
pub mod outputs;
pub mod step;
pub mod stl;
pub mod threemf;

pub use outputs::{Format, Rendered};

use std::io::{self, BufWriter, Write};
use std::path::Path;

/// Writes `bytes` to `path` through a temporary file in the same folder and a rename.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> io::Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let mut tmp = tempfile::Builder::new()
        .prefix(".pulleygen-")
        .suffix(".tmp")
        .tempfile_in(dir)?;
    {
        let mut w = BufWriter::new(tmp.as_file_mut());
        w.write_all(bytes)?;
        w.flush()?;
    }
    // tempfile creates 0600 files; outputs are ordinary shareable files.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        tmp.as_file()
            .set_permissions(std::fs::Permissions::from_mode(0o644))?;
    }
    tmp.as_file().sync_all()?;
    tmp.persist(path).map_err(|e| e.error)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn atomic_write_replaces_whole_file_and_leaves_no_temporary() {
        let dir = tempfile::tempdir().expect("tmp");
        let path = dir.path().join("a.txt");
        write_atomic(&path, b"first, longer content").expect("write");
        write_atomic(&path, b"second").expect("write");
        assert_eq!(std::fs::read(&path).expect("read"), b"second");
        let names: Vec<_> = std::fs::read_dir(dir.path())
            .expect("dir")
            .map(|e| e.expect("entry").file_name())
            .collect();
        assert_eq!(names, vec![std::ffi::OsString::from("a.txt")]);
    }

    #[test]
    fn atomic_write_into_a_missing_folder_fails_and_creates_nothing() {
        let dir = tempfile::tempdir().expect("tmp");
        let path = dir.path().join("missing/a.txt");
        assert!(write_atomic(&path, b"x").is_err());
        assert!(!dir.path().join("missing").exists());
    }
}
