//! Input files read with bounds: only regular files (a FIFO would hang the reader, `/dev/zero`
//! never ends, a folder has no bytes), and at most a stated number of bytes. Shared by every
//! reader of a file the user names: specs (pulley, search, robot, a robot's passings), bench
//! logs, `diff`'s inputs.
//!
//! Takes a path and a limit; gives the bytes or an `io::Error` whose message says what the path
//! is and what was expected, for the caller to wrap with the file's name.

use std::io::{self, Read};
use std::path::Path;

/// The largest spec file (YAML): the configs are a few KB; a megabyte is already absurd.
pub const SPEC_LIMIT: u64 = 1 << 20;

/// The largest bench log (CSV): a million rows of four readings is about 40 MB.
pub const LOG_LIMIT: u64 = 64 << 20;

/// The largest file `diff` reads, and the largest part it inflates from a 3MF package: the
/// biggest outputs of the configs are about 11 MB (STEP).
pub const DIFF_LIMIT: u64 = 256 << 20;

/// A byte count as the messages show it: `1 MiB`, `64 MiB`, or bytes.
pub fn size_text(bytes: u64) -> String {
    if bytes >= 1 << 20 && bytes % (1 << 20) == 0 {
        format!("{} MiB", bytes >> 20)
    } else {
        format!("{bytes} bytes")
    }
}

/// What a file that is not a regular file is, for the message.
fn kind_of(t: std::fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return "a FIFO (named pipe)";
        }
        if t.is_char_device() {
            return "a character device";
        }
        if t.is_block_device() {
            return "a block device";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    if t.is_dir() { "a folder" } else { "not a file" }
}

/// Opens `path` for reading without waiting for a FIFO's writer.
fn open(path: &Path) -> io::Result<std::fs::File> {
    let mut options = std::fs::OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        options.custom_flags(rustix::fs::OFlags::NONBLOCK.bits() as i32);
    }
    options.open(path)
}

fn too_large(size: u64, limit: u64, what: &str) -> io::Error {
    io::Error::new(
        io::ErrorKind::InvalidData,
        format!(
            "{} is more than the {} {what} may have",
            size_text(size),
            size_text(limit)
        ),
    )
}

/// The bytes of `path`, a regular file of at most `limit` bytes; `what` names what the file
/// should be ("a spec file") in the messages.
pub fn read_bounded(path: &Path, limit: u64, what: &str) -> io::Result<Vec<u8>> {
    let file = open(path)?;
    let meta = file.metadata()?;
    if !meta.is_file() {
        return Err(io::Error::new(
            io::ErrorKind::InvalidInput,
            format!(
                "{}, not a regular file: expected {what}",
                kind_of(meta.file_type())
            ),
        ));
    }
    if meta.len() > limit {
        return Err(too_large(meta.len(), limit, what));
    }
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    // The file may grow while it is read: never more than the limit and one byte.
    file.take(limit + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit {
        return Err(too_large(bytes.len() as u64, limit, what));
    }
    Ok(bytes)
}

/// At most `limit` bytes from `reader` (an entry of an archive), refused past that.
pub fn read_capped(reader: impl Read, limit: u64, what: &str) -> io::Result<Vec<u8>> {
    let mut bytes = Vec::new();
    reader.take(limit + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit {
        return Err(io::Error::new(
            io::ErrorKind::InvalidData,
            format!("more than the {} {what} may have", size_text(limit)),
        ));
    }
    Ok(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_regular_files_within_the_limit_are_read() {
        let dir = tempfile::tempdir().expect("tmp");
        let file = dir.path().join("a.yaml");
        std::fs::write(&file, b"12345").expect("write");
        assert_eq!(
            read_bounded(&file, 5, "a spec file").expect("fits"),
            b"12345"
        );
        let e = read_bounded(&file, 4, "a spec file").unwrap_err();
        assert_eq!(
            e.to_string(),
            "5 bytes is more than the 4 bytes a spec file may have"
        );
        let e = read_bounded(dir.path(), 5, "a spec file").unwrap_err();
        assert_eq!(
            e.to_string(),
            "a folder, not a regular file: expected a spec file"
        );
        #[cfg(unix)]
        {
            let e = read_bounded(Path::new("/dev/zero"), 5, "a spec file").unwrap_err();
            assert!(e.to_string().starts_with("a character device"), "{e}");
        }
    }

    #[test]
    fn a_reader_is_cut_at_the_limit() {
        let zeros = std::io::repeat(0);
        let e = read_capped(zeros, 1 << 20, "a part").unwrap_err();
        assert_eq!(e.to_string(), "more than the 1 MiB a part may have");
        assert_eq!(read_capped(&b"abc"[..], 3, "a part").expect("fits"), b"abc");
    }
}
