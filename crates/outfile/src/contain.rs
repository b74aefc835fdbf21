//! Path containment for writers (issue #15, class 1, defence in depth): a relative file name
//! built from input data is joined to an output folder only if the result stays inside it.
//!
//! Names are already checked at load ([`crate::check_name`]); this second check catches any
//! path that a future code path forgets to validate. It is lexical: the relative path may hold
//! only plain components (no `..`, no root, no drive prefix, no NUL byte). Symbolic links inside
//! the folder are not followed here; the folders firepath writes into are its own fresh staging
//! folders ([`crate::OutputClaim`]), which hold no links.

use std::io;
use std::path::{Component, Path, PathBuf};

/// `root.join(rel)` if `rel` is a relative path of plain components, else an
/// [`io::ErrorKind::InvalidInput`] error naming both.
///
/// ```
/// use std::path::Path;
/// let root = Path::new("out");
/// assert_eq!(outfile::contained_join(root, "uav1/front.csv").unwrap(), Path::new("out/uav1/front.csv"));
/// assert!(outfile::contained_join(root, "../x.csv").is_err());
/// assert!(outfile::contained_join(root, "/etc/x.csv").is_err());
/// ```
pub fn contained_join(root: impl AsRef<Path>, rel: impl AsRef<Path>) -> io::Result<PathBuf> {
    let (root, rel) = (root.as_ref(), rel.as_ref());
    let refuse = |why: &str| {
        io::Error::new(
            io::ErrorKind::InvalidInput,
            format!(
                "refusing to write {:?} under {}: {why} (expected a path that stays inside the \
                 output folder)",
                rel.as_os_str(),
                root.display()
            ),
        )
    };
    if rel.as_os_str().is_empty() {
        return Err(refuse("the name is empty"));
    }
    if rel.as_os_str().as_encoded_bytes().contains(&0) {
        return Err(refuse("it contains a NUL byte"));
    }
    let mut out = root.to_path_buf();
    for c in rel.components() {
        match c {
            Component::Normal(part) => out.push(part),
            Component::CurDir => {}
            Component::ParentDir => return Err(refuse("it contains `..`")),
            Component::RootDir | Component::Prefix(_) => {
                return Err(refuse("it is an absolute path"))
            }
        }
    }
    if out == root {
        return Err(refuse("it names the folder itself"));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escaping_paths_are_refused() {
        let root = Path::new("/tmp/out");
        for bad in ["../x", "a/../../x", "/etc/passwd", "", ".", "./", "a\0b/c"] {
            let e = contained_join(root, bad).unwrap_err();
            assert_eq!(e.kind(), io::ErrorKind::InvalidInput, "{bad:?}");
            assert!(e.to_string().contains("/tmp/out"), "{e}");
        }
        assert_eq!(
            contained_join(root, "./uav-1/front.csv").unwrap(),
            Path::new("/tmp/out/uav-1/front.csv")
        );
        assert_eq!(
            contained_join(root, "a..b/c").unwrap(),
            Path::new("/tmp/out/a..b/c")
        );
    }
}
