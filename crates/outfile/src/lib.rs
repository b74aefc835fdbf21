//! Crash-safe output files.
//!
//! Every file firepath writes (objective CSVs, campaign results, mission
//! files, figures, reports) goes through [`write_atomic`]: the bytes are
//! written to a temporary file in the destination folder, flushed to disk,
//! and renamed over the destination. A crash or a `SIGKILL` at any moment
//! leaves either the old file or the complete new one, never half a file.
//!
//! Two destinations are not replaced: a symbolic link keeps being a link (the file it points
//! to is replaced atomically), and a destination that exists and is not a regular file — a
//! device such as `/dev/stdout` or `/dev/null`, a FIFO — is written into directly, since
//! renaming over it would swap the device for a plain file (as root, `--output /dev/full`
//! did exactly that).
//!
//! Also here, for every writer: the one naming rule for identifiers that become file names
//! ([`check_name`], [`case_collision`]), path containment ([`contained_join`]) and the
//! exclusive claim of an output folder ([`OutputClaim`]), and exact file-kind words for
//! messages ([`file_kind`], [`regular_file_problem`]).

mod claim;
mod contain;
mod kind;
mod name;

pub use claim::{ClaimError, OutputClaim};
pub use contain::contained_join;
pub use kind::{file_kind, regular_file_problem};
pub use name::{case_collision, check_name, NameError, MAX_NAME_LEN, NAME_RULE};

use std::fs::{self, File};
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

static COUNTER: AtomicU64 = AtomicU64::new(0);

/// The temporary name used while writing `path`: a hidden sibling that
/// carries the process id and a counter, so concurrent writers never clash.
fn temp_path(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    path.with_file_name(format!(".{name}.{}.{n}.tmp", std::process::id()))
}

/// Writes `contents` to `path` atomically (temp file + fsync + rename).
///
/// The parent folder must exist. Errors carry the path that failed.
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let path = dir.path().join("front.csv");
/// outfile::write_atomic(&path, b"1,2\n").unwrap();
/// assert_eq!(std::fs::read(&path).unwrap(), b"1,2\n");
/// ```
pub fn write_atomic(path: impl AsRef<Path>, contents: impl AsRef<[u8]>) -> io::Result<()> {
    write_atomic_with(path, |w| w.write_all(contents.as_ref()))
}

/// Like [`write_atomic`], streaming the contents through `fill`.
pub fn write_atomic_with(
    path: impl AsRef<Path>,
    fill: impl FnOnce(&mut io::BufWriter<&File>) -> io::Result<()>,
) -> io::Result<()> {
    let given = path.as_ref();
    let with_path =
        |e: io::Error| io::Error::new(e.kind(), format!("cannot write {}: {e}", given.display()));
    if let Ok(meta) = fs::metadata(given) {
        let kind = meta.file_type();
        if !kind.is_file() && !kind.is_dir() {
            return write_in_place(given, fill).map_err(with_path);
        }
    }
    let resolved;
    let path = if fs::symlink_metadata(given).is_ok_and(|m| m.file_type().is_symlink()) {
        resolved = fs::canonicalize(given).map_err(with_path)?;
        resolved.as_path()
    } else {
        given
    };
    let tmp = temp_path(path);
    let result = (|| {
        let file = File::create(&tmp)?;
        {
            let mut w = io::BufWriter::new(&file);
            fill(&mut w)?;
            w.flush()?;
        }
        file.sync_all()?;
        fs::rename(&tmp, path)
    })();
    if let Err(e) = result {
        let _ = fs::remove_file(&tmp);
        return Err(with_path(e));
    }
    Ok(())
}

/// Streams into an existing non-regular destination (device, FIFO) without replacing it.
fn write_in_place(
    path: &Path,
    fill: impl FnOnce(&mut io::BufWriter<&File>) -> io::Result<()>,
) -> io::Result<()> {
    let file = fs::OpenOptions::new().write(true).open(path)?;
    let mut w = io::BufWriter::new(&file);
    fill(&mut w)?;
    w.flush()
}

/// Removes temporary files left in `dir` by writers that were killed
/// mid-write (hidden `.NAME.PID.N.tmp` siblings). Returns how many.
pub fn remove_stale_temporaries(dir: impl AsRef<Path>) -> io::Result<usize> {
    let mut removed = 0;
    for entry in fs::read_dir(dir)? {
        let entry = entry?;
        let name = entry.file_name().to_string_lossy().into_owned();
        if name.starts_with('.') && name.ends_with(".tmp") && entry.file_type()?.is_file() {
            fs::remove_file(entry.path())?;
            removed += 1;
        }
    }
    Ok(removed)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn replaces_whole_file_and_leaves_no_temporary() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("a.txt");
        write_atomic(&p, "first version, long").unwrap();
        write_atomic(&p, "second").unwrap();
        assert_eq!(fs::read_to_string(&p).unwrap(), "second");
        let names: Vec<_> = fs::read_dir(dir.path()).unwrap().collect();
        assert_eq!(names.len(), 1);
    }

    #[test]
    fn failure_keeps_old_file_and_names_path() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("b.txt");
        write_atomic(&p, "old").unwrap();
        let err = write_atomic_with(&p, |w| {
            w.write_all(b"partial")?;
            Err(io::Error::other("boom"))
        })
        .unwrap_err();
        assert!(err.to_string().contains("b.txt"));
        assert_eq!(fs::read_to_string(&p).unwrap(), "old");
        assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 1);
        let missing = dir.path().join("no/such/dir/c.txt");
        assert!(write_atomic(&missing, "x").is_err());
    }

    /// A FIFO in a temporary folder stands for `/dev/stdout` and other devices (a test must
    /// never risk replacing a real device node).
    #[cfg(unix)]
    #[test]
    fn a_fifo_is_written_into_not_replaced() {
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("pipe");
        let made = std::process::Command::new("mkfifo").arg(&fifo).status();
        assert!(made.is_ok_and(|s| s.success()), "mkfifo failed");
        let reader = {
            let fifo = fifo.clone();
            std::thread::spawn(move || fs::read_to_string(fifo).unwrap())
        };
        write_atomic(&fifo, "through the pipe\n").unwrap();
        // Checked before joining: had the FIFO been replaced, the reader would wait forever.
        assert!(!fs::symlink_metadata(&fifo).unwrap().file_type().is_file());
        assert_eq!(reader.join().unwrap(), "through the pipe\n");
        // Nothing else was created beside it.
        assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 1);
    }

    #[cfg(unix)]
    #[test]
    fn a_symlink_stays_a_link_to_the_replaced_file() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("real.csv");
        let link = dir.path().join("link.csv");
        fs::write(&target, "old").unwrap();
        std::os::unix::fs::symlink(&target, &link).unwrap();
        write_atomic(&link, "new").unwrap();
        assert!(fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink());
        assert_eq!(fs::read_to_string(&target).unwrap(), "new");
        assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 2);
        // A dangling link is an error naming it, not a silent replacement.
        let dangling = dir.path().join("dangling.csv");
        std::os::unix::fs::symlink(dir.path().join("gone.csv"), &dangling).unwrap();
        let e = write_atomic(&dangling, "x").unwrap_err();
        assert!(e.to_string().contains("dangling.csv"), "{e}");
        assert!(fs::symlink_metadata(&dangling)
            .unwrap()
            .file_type()
            .is_symlink());
    }

    #[test]
    fn stale_temporaries_are_removed() {
        let dir = tempfile::tempdir().unwrap();
        fs::write(dir.path().join(".x.csv.1.0.tmp"), "half").unwrap();
        fs::write(dir.path().join("x.csv"), "whole").unwrap();
        assert_eq!(remove_stale_temporaries(dir.path()).unwrap(), 1);
        assert!(dir.path().join("x.csv").exists());
    }
}
