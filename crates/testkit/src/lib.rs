//! Test-only helpers shared by the workspace's test suites.
//!
//! Oracle and reference data live in `../shared` next to the workspace root
//! and are read at test time, never copied into the repository.

use std::path::PathBuf;

/// The workspace root (two levels above this crate's manifest).
pub fn workspace_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join("..")
}

/// `../shared` relative to the workspace root, or `FIREPATH_SHARED` when set.
///
/// Returns `None` (the caller skips, printing why) when the folder is
/// missing on a developer machine; **panics** when the `CI` environment
/// variable is set, because a CI run without the oracles must fail, not skip.
pub fn shared_dir() -> Option<PathBuf> {
    let dir = std::env::var_os("FIREPATH_SHARED")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace_root().join("..").join("shared"));
    if dir.is_dir() {
        return Some(dir);
    }
    if std::env::var_os("CI").is_some() {
        panic!(
            "CI is set but the shared oracle folder {} is missing",
            dir.display()
        );
    }
    eprintln!(
        "skipping: shared oracle folder {} not found (set FIREPATH_SHARED)",
        dir.display()
    );
    None
}

/// A path inside the shared folder, with the same skip/fail rule as
/// [`shared_dir`]; also fails under CI when the file itself is missing.
pub fn shared_file(relative: &str) -> Option<PathBuf> {
    let path = shared_dir()?.join(relative);
    if path.exists() {
        return Some(path);
    }
    if std::env::var_os("CI").is_some() {
        panic!("CI is set but {} is missing", path.display());
    }
    eprintln!("skipping: {} not found", path.display());
    None
}

/// Skips the current test (returns from it) when the shared file is absent
/// outside CI. Usage: `let path = testkit::require_shared!("data/pf/UF1.csv");`
#[macro_export]
macro_rules! require_shared {
    ($rel:expr) => {
        match $crate::shared_file($rel) {
            Some(p) => p,
            None => return,
        }
    };
}

#[cfg(test)]
mod tests {
    #[test]
    fn root_has_workspace_manifest() {
        assert!(super::workspace_root().join("Cargo.toml").is_file());
    }
}
