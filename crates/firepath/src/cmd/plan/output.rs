//! The output folder of `firepath plan` (the files themselves come from
//! [`planner::PlanOutcome::artefacts`]): created before the optimization so an unwritable
//! place fails first, and removed again when the run fails.

use std::path::{Path, PathBuf};

use anyhow::{bail, Context as _};

/// The output folder: created before the optimization (so an unwritable place fails first)
/// and removed again by [`OutputDir::discard`] when the run fails.
#[derive(Debug)]
pub struct OutputDir {
    path: PathBuf,
    /// True when this run created the folder (then discarding removes it whole).
    created: bool,
}

impl OutputDir {
    /// Creates `out` (default `firepath-out/<scenario>-<UTC timestamp>`). An existing folder
    /// must be empty.
    pub fn create(out: Option<PathBuf>, scenario_name: &str) -> anyhow::Result<Self> {
        let path = match out {
            Some(p) => p,
            None => default_dir(scenario_name),
        };
        let created = if path.exists() {
            if !path.is_dir() {
                bail!(
                    "output folder {}: exists and is not a folder (expected a new or empty folder)",
                    path.display()
                );
            }
            let non_empty = std::fs::read_dir(&path)
                .with_context(|| format!("output folder {}: cannot be read", path.display()))?
                .next()
                .is_some();
            if non_empty {
                bail!(
                    "output folder {}: is not empty (expected a new or empty folder; pick \
                     another --out)",
                    path.display()
                );
            }
            false
        } else {
            std::fs::create_dir_all(&path)
                .with_context(|| format!("output folder {}: cannot be created", path.display()))?;
            true
        };
        let dir = Self { path, created };
        // An existing but read-only folder: find out now, not after the optimization.
        let probe = dir.path.join(".firepath-write-test");
        if let Err(e) = outfile::write_atomic(&probe, b"") {
            dir.discard();
            bail!("output folder {}: not writable ({e})", dir.path.display());
        }
        let _ = std::fs::remove_file(&probe);
        Ok(dir)
    }

    /// The folder.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Writes every file (creating sub-folders), each atomically.
    pub fn write_all(&self, files: &[planner::Artefact]) -> anyhow::Result<()> {
        Ok(planner::write_artefacts(&self.path, files)?)
    }

    /// Removes what this run wrote: the whole folder if the run created it, else nothing
    /// but its own files (it found the folder empty, so everything in it is ours).
    pub fn discard(&self) {
        if self.created {
            let _ = std::fs::remove_dir_all(&self.path);
        } else if let Ok(entries) = std::fs::read_dir(&self.path) {
            for e in entries.flatten() {
                let p = e.path();
                let _ = if p.is_dir() {
                    std::fs::remove_dir_all(&p)
                } else {
                    std::fs::remove_file(&p)
                };
            }
        }
    }
}

/// `firepath-out/<scenario>-<YYYYMMDDTHHMMSSZ>`, with `-2`, `-3`, … when taken.
fn default_dir(scenario_name: &str) -> PathBuf {
    let stem: String = scenario_name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    let base = PathBuf::from("firepath-out")
        .join(format!("{stem}-{}", planner::artefacts::utc_timestamp()));
    let mut p = base.clone();
    let mut k = 2;
    while p.exists() {
        p = PathBuf::from(format!("{}-{k}", base.display()));
        k += 1;
    }
    p
}
