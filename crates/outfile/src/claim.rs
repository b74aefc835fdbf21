//! One claim per output folder (issue #15, class 2): of several runs started together with the
//! same output folder, exactly one proceeds and the others get one clear error.
//!
//! [`OutputClaim::new`] takes an exclusive lock (`flock`, via `std::fs::File::try_lock`) on a
//! hidden claim file beside the destination, `.NAME.claim`. The kernel drops the lock when the
//! process ends, however it ends, so a killed run never blocks the next one. With the lock
//! held it removes the staging folders that killed runs left (`.NAME.PID.N.staging`), checks
//! that the destination is absent or an empty folder, and creates a fresh staging folder beside
//! it. Files are written into the staging folder ([`OutputClaim::write`], each atomically) and
//! [`OutputClaim::commit`] renames it into place — one `rename(2)` when the destination did not
//! exist, else one rename per top-level entry into the (empty, still claimed) folder. Dropping
//! an uncommitted claim removes the staging folder, so an error or a cancelled run leaves
//! nothing; a `SIGKILL` leaves at most the staging folder, removed by the next claim.
//!
//! Lock-file deletion is race-free: after locking, the claimer checks that the path still names
//! the file it locked (a releasing run deletes the file before unlocking) and retries otherwise.

use std::fs::{self, File};
use std::io;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

static STAGING_COUNTER: AtomicU64 = AtomicU64::new(0);

/// Why a folder could not be claimed or committed.
#[derive(Debug)]
#[non_exhaustive]
pub enum ClaimError {
    /// Another run holds the claim on this folder right now.
    Busy {
        /// The destination.
        dest: PathBuf,
    },
    /// The destination exists and holds files.
    NotEmpty {
        /// The destination.
        dest: PathBuf,
    },
    /// The destination exists and is not a folder, or names no folder (`/`).
    NotAFolder {
        /// The destination.
        dest: PathBuf,
    },
    /// A file-system operation failed.
    Io {
        /// The destination.
        dest: PathBuf,
        /// What was being done.
        doing: &'static str,
        /// The OS error.
        error: io::Error,
    },
}

impl std::fmt::Display for ClaimError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ClaimError::Busy { dest } => write!(
                f,
                "output folder {}: another firepath run is writing it right now (expected a \
                 folder no other run uses; pick another --out)",
                dest.display()
            ),
            ClaimError::NotEmpty { dest } => write!(
                f,
                "output folder {}: is not empty (expected a new or empty folder; pick another \
                 --out)",
                dest.display()
            ),
            ClaimError::NotAFolder { dest } => write!(
                f,
                "output folder {}: exists and is not a folder (expected a new or empty folder)",
                dest.display()
            ),
            ClaimError::Io { dest, doing, error } => {
                write!(
                    f,
                    "output folder {}: cannot {doing}: {error}",
                    dest.display()
                )
            }
        }
    }
}

impl std::error::Error for ClaimError {}

/// An exclusively claimed output folder being filled through a staging folder (module docs).
#[derive(Debug)]
pub struct OutputClaim {
    dest: PathBuf,
    staging: PathBuf,
    lock_path: PathBuf,
    lock: Option<File>,
    dest_existed: bool,
    committed: bool,
}

impl OutputClaim {
    /// Claims `dest` (absent, or an empty folder; a symbolic link is followed). Creates missing
    /// parent folders.
    pub fn new(dest: impl AsRef<Path>) -> Result<Self, ClaimError> {
        let given = dest.as_ref();
        let io_err = |doing, error| ClaimError::Io {
            dest: given.to_path_buf(),
            doing,
            error,
        };
        // Resolve `.`/`..`/links of an existing destination so it has a name and a parent.
        let dest = if fs::symlink_metadata(given).is_ok() {
            fs::canonicalize(given).map_err(|e| io_err("resolve the path", e))?
        } else {
            given.to_path_buf()
        };
        let Some(name) = dest.file_name().map(|n| n.to_string_lossy().into_owned()) else {
            return Err(ClaimError::NotAFolder {
                dest: given.to_path_buf(),
            });
        };
        let parent = match dest.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        fs::create_dir_all(&parent).map_err(|e| io_err("create its parent folder", e))?;
        let lock_path = parent.join(format!(".{name}.claim"));
        let lock = lock_exclusive(&lock_path).map_err(|e| match e {
            Locked::Busy => ClaimError::Busy {
                dest: given.to_path_buf(),
            },
            Locked::Io(e) => io_err("create its claim file", e),
        })?;
        // From here on a failure drops `claim`, which releases the lock and removes the file.
        let mut claim = Self {
            dest: given.to_path_buf(),
            staging: PathBuf::new(),
            lock_path,
            lock: Some(lock),
            dest_existed: false,
            committed: false,
        };
        remove_stale_staging(&parent, &name)
            .map_err(|e| io_err("remove stale staging folders", e))?;
        match fs::metadata(&dest) {
            Ok(m) if !m.is_dir() => {
                return Err(ClaimError::NotAFolder {
                    dest: claim.dest.clone(),
                })
            }
            Ok(_) => {
                let mut entries = fs::read_dir(&dest).map_err(|e| io_err("read it", e))?;
                if entries.next().is_some() {
                    return Err(ClaimError::NotEmpty {
                        dest: claim.dest.clone(),
                    });
                }
                // Find out now, not after the work, if the files could not be moved in.
                let probe = dest.join(format!(".{name}.write-test"));
                File::create(&probe).map_err(|e| io_err("write into it", e))?;
                let _ = fs::remove_file(&probe);
                claim.dest_existed = true;
            }
            Err(e) if e.kind() == io::ErrorKind::NotFound => {}
            Err(e) => return Err(io_err("inspect it", e)),
        }
        let n = STAGING_COUNTER.fetch_add(1, Ordering::Relaxed);
        let staging = parent.join(format!(".{name}.{}.{n}.staging", std::process::id()));
        fs::create_dir(&staging).map_err(|e| io_err("create its staging folder", e))?;
        claim.staging = staging;
        claim.dest = dest;
        Ok(claim)
    }

    /// The destination (resolved when it existed).
    pub fn dest(&self) -> &Path {
        &self.dest
    }

    /// The staging folder the files go into until [`OutputClaim::commit`].
    pub fn staging(&self) -> &Path {
        &self.staging
    }

    /// Writes `bytes` to `rel` inside the staging folder (creating sub-folders) atomically;
    /// refuses a `rel` that would leave it ([`crate::contained_join`]).
    pub fn write(&self, rel: impl AsRef<Path>, bytes: impl AsRef<[u8]>) -> io::Result<PathBuf> {
        let path = crate::contained_join(&self.staging, rel.as_ref())?;
        if let Some(parent) = path.parent() {
            fs::create_dir_all(parent).map_err(|e| {
                io::Error::new(
                    e.kind(),
                    format!("cannot create the folder {}: {e}", parent.display()),
                )
            })?;
        }
        crate::write_atomic(&path, bytes)?;
        Ok(path)
    }

    /// Moves the staged files into the destination and releases the claim.
    pub fn commit(mut self) -> Result<PathBuf, ClaimError> {
        let io_err = |dest: &Path, error| ClaimError::Io {
            dest: dest.to_path_buf(),
            doing: "move the finished files into place",
            error,
        };
        if self.dest_existed {
            for entry in fs::read_dir(&self.staging).map_err(|e| io_err(&self.dest, e))? {
                let entry = entry.map_err(|e| io_err(&self.dest, e))?;
                fs::rename(entry.path(), self.dest.join(entry.file_name()))
                    .map_err(|e| io_err(&self.dest, e))?;
            }
            fs::remove_dir(&self.staging).map_err(|e| io_err(&self.dest, e))?;
        } else {
            fs::rename(&self.staging, &self.dest).map_err(|e| io_err(&self.dest, e))?;
        }
        self.committed = true;
        Ok(self.dest.clone())
    }
}

impl Drop for OutputClaim {
    fn drop(&mut self) {
        if !self.committed && !self.staging.as_os_str().is_empty() {
            let _ = fs::remove_dir_all(&self.staging);
        }
        // Delete the claim file while still holding the lock; a waiter that opened it before
        // sees the path no longer names its file and retries (`lock_exclusive`).
        if let Some(lock) = self.lock.take() {
            let _ = fs::remove_file(&self.lock_path);
            drop(lock);
        }
    }
}

enum Locked {
    Busy,
    Io(io::Error),
}

/// Opens (creating) and exclusively locks `path`, making sure the locked file is still the one
/// at `path` (a releasing claim deletes it before unlocking).
fn lock_exclusive(path: &Path) -> Result<File, Locked> {
    for _ in 0..100 {
        let file = fs::OpenOptions::new()
            .create(true)
            .truncate(false)
            .write(true)
            .open(path)
            .map_err(Locked::Io)?;
        match file.try_lock() {
            Ok(()) => {}
            Err(fs::TryLockError::WouldBlock) => return Err(Locked::Busy),
            Err(fs::TryLockError::Error(e)) => return Err(Locked::Io(e)),
        }
        if same_file(&file, path) {
            return Ok(file);
        }
    }
    Err(Locked::Busy)
}

#[cfg(unix)]
fn same_file(file: &File, path: &Path) -> bool {
    use std::os::unix::fs::MetadataExt as _;
    match (file.metadata(), fs::metadata(path)) {
        (Ok(a), Ok(b)) => a.dev() == b.dev() && a.ino() == b.ino(),
        _ => false,
    }
}

#[cfg(not(unix))]
fn same_file(_file: &File, path: &Path) -> bool {
    path.exists()
}

/// Removes `.NAME.PID.N.staging` folders beside the destination (only called with the claim
/// held, so none of them belongs to a live run). Returns how many.
fn remove_stale_staging(parent: &Path, name: &str) -> io::Result<usize> {
    let prefix = format!(".{name}.");
    let mut removed = 0;
    for entry in fs::read_dir(parent)? {
        let entry = entry?;
        let file_name = entry.file_name().to_string_lossy().into_owned();
        let Some(middle) = file_name
            .strip_prefix(&prefix)
            .and_then(|rest| rest.strip_suffix(".staging"))
        else {
            continue;
        };
        let is_ours = middle.split('.').count() == 2
            && middle
                .split('.')
                .all(|p| !p.is_empty() && p.bytes().all(|b| b.is_ascii_digit()));
        if is_ours && entry.file_type()?.is_dir() {
            fs::remove_dir_all(entry.path())?;
            removed += 1;
        }
    }
    Ok(removed)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::{Arc, Barrier};

    fn names(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn commit_moves_the_staged_files_into_place_and_leaves_nothing_else() {
        let tmp = tempfile::tempdir().unwrap();
        let dest = tmp.path().join("out");
        let claim = OutputClaim::new(&dest).unwrap();
        claim.write("uav1/front.csv", "1,2\n").unwrap();
        claim.write("run.json", "{}").unwrap();
        assert!(!dest.exists(), "nothing visible before the commit");
        assert!(claim.write("../escape.csv", "x").is_err());
        assert_eq!(claim.commit().unwrap(), dest);
        assert_eq!(names(tmp.path()), ["out"]);
        assert_eq!(names(&dest), ["run.json", "uav1"]);
        assert_eq!(
            fs::read_to_string(dest.join("uav1/front.csv")).unwrap(),
            "1,2\n"
        );
        // Now it is not empty: a second run is refused.
        let e = OutputClaim::new(&dest).unwrap_err();
        assert!(matches!(e, ClaimError::NotEmpty { .. }), "{e}");
        assert_eq!(names(tmp.path()), ["out"]);
    }

    #[test]
    fn an_existing_empty_folder_is_filled_in_place() {
        let tmp = tempfile::tempdir().unwrap();
        let dest = tmp.path().join("empty");
        fs::create_dir(&dest).unwrap();
        let claim = OutputClaim::new(&dest).unwrap();
        claim.write("a.txt", "a").unwrap();
        claim.commit().unwrap();
        assert_eq!(names(&dest), ["a.txt"]);
        assert_eq!(names(tmp.path()), ["empty"]);
        let file = tmp.path().join("file");
        fs::write(&file, "x").unwrap();
        let e = OutputClaim::new(&file).unwrap_err();
        assert!(matches!(e, ClaimError::NotAFolder { .. }), "{e}");
    }

    #[test]
    fn a_dropped_claim_leaves_nothing_and_stale_staging_is_removed() {
        let tmp = tempfile::tempdir().unwrap();
        let dest = tmp.path().join("out");
        {
            let claim = OutputClaim::new(&dest).unwrap();
            claim.write("x.csv", "half").unwrap();
        }
        assert!(names(tmp.path()).is_empty(), "{:?}", names(tmp.path()));
        // What a SIGKILLed run leaves: a staging folder (and its unlocked claim file).
        fs::create_dir_all(tmp.path().join(".out.4242.7.staging/uav1")).unwrap();
        fs::write(tmp.path().join(".out.claim"), "").unwrap();
        fs::create_dir(tmp.path().join(".out.not-ours.staging")).unwrap();
        let claim = OutputClaim::new(&dest).unwrap();
        claim.commit().unwrap();
        assert_eq!(names(tmp.path()), [".out.not-ours.staging", "out"]);
    }

    /// Many claimers at once: exactly one wins, every other one is told the folder is busy.
    #[test]
    fn of_many_concurrent_claims_exactly_one_proceeds() {
        for round in 0..20 {
            let tmp = tempfile::tempdir().unwrap();
            let dest = Arc::new(tmp.path().join("out"));
            let n = 12;
            let start = Arc::new(Barrier::new(n));
            let tried = Arc::new(Barrier::new(n));
            let handles: Vec<_> = (0..n)
                .map(|k| {
                    let (dest, start, tried) = (dest.clone(), start.clone(), tried.clone());
                    std::thread::spawn(move || {
                        start.wait();
                        let claim = OutputClaim::new(&*dest);
                        tried.wait(); // the winner holds its claim until everyone has tried
                        match claim {
                            Ok(c) => {
                                c.write(format!("from-{k}.txt"), "x").unwrap();
                                c.commit().unwrap();
                                Ok(k)
                            }
                            Err(e) => Err(e),
                        }
                    })
                })
                .collect();
            let results: Vec<_> = handles.into_iter().map(|h| h.join().unwrap()).collect();
            let winners: Vec<usize> = results
                .iter()
                .filter_map(|r| r.as_ref().ok().copied())
                .collect();
            assert_eq!(winners.len(), 1, "round {round}: {results:?}");
            for r in &results {
                if let Err(e) = r {
                    assert!(matches!(e, ClaimError::Busy { .. }), "round {round}: {e}");
                    assert!(e.to_string().contains("another firepath run"), "{e}");
                }
            }
            assert_eq!(names(&dest), [format!("from-{}.txt", winners[0])]);
            assert_eq!(names(tmp.path()), ["out"]);
        }
    }
}
