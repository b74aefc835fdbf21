//! The output folder of `firepath plan` (the files themselves come from
//! [`planner::PlanOutcome::artefacts`]), claimed before the optimization so an unwritable or
//! busy place fails first.

use std::path::PathBuf;

use anyhow::Context as _;

/// The output folder, claimed before the optimization (so an unwritable or busy place fails
/// first) through [`outfile::OutputClaim`]: of several runs started with the same `--out`
/// exactly one proceeds; files go into a hidden staging folder and appear together when
/// [`OutputDir::write_all`] commits them. Dropped without committing (an error, a
/// cancellation), it leaves nothing behind.
#[derive(Debug)]
pub struct OutputDir {
    claim: outfile::OutputClaim,
}

impl OutputDir {
    /// Claims `out` (default `firepath-out/<scenario>-<UTC timestamp>`). An existing folder
    /// must be empty.
    pub fn create(out: Option<PathBuf>, scenario_name: &str) -> anyhow::Result<Self> {
        let path = match out {
            Some(p) => p,
            None => default_dir(scenario_name),
        };
        Ok(Self {
            claim: outfile::OutputClaim::new(&path)?,
        })
    }

    /// Writes every file (creating sub-folders; each path must stay inside the folder), each
    /// atomically, then moves them into place. Returns the output folder.
    pub fn write_all(self, files: &[planner::Artefact]) -> anyhow::Result<PathBuf> {
        for a in files {
            self.claim
                .write(&a.path, &a.bytes)
                .with_context(|| format!("{}: cannot write", a.path.display()))?;
        }
        Ok(self.claim.commit()?)
    }
}

/// `firepath-out/<scenario>-<YYYYMMDDTHHMMSSZ>`, with `-2`, `-3`, … when taken.
pub(super) fn default_dir(scenario_name: &str) -> PathBuf {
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
