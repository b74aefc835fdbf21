//! Atomic file output for the DEM writers, through the workspace's `outfile` crate (temporary
//! file in the same folder, synced, then renamed), so a crash never leaves half a file.

use std::io::{self, Write};
use std::path::Path;

use crate::error::DemError;

/// Writes `path` atomically with `body`, which receives a buffered writer.
pub(crate) fn atomic_write(
    path: &Path,
    body: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> Result<(), DemError> {
    outfile::write_atomic_with(path, |w| body(w)).map_err(|source| DemError::Write {
        path: path.into(),
        source,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_write_error_says_write_and_names_the_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("no/such/folder/out.asc");
        let e = atomic_write(&path, |w| w.write_all(b"x")).unwrap_err();
        let m = e.to_string();
        assert!(matches!(e, DemError::Write { .. }), "{m}");
        assert!(
            m.starts_with("cannot write ") && m.contains("out.asc"),
            "{m}"
        );
        let ok = dir.path().join("out.asc");
        atomic_write(&ok, |w| w.write_all(b"ncols 1\n")).unwrap();
        assert_eq!(std::fs::read(&ok).unwrap(), b"ncols 1\n");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }
}
