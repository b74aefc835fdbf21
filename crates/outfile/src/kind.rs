//! Exact names of file kinds for messages (issue #15, class 4): a path that exists but is not a
//! regular file is "a folder", "a FIFO", "a character device", … — never "not found".

use std::fs::Metadata;
use std::io;
use std::path::Path;

/// What `meta` describes, as a message says it: "a regular file", "a folder", "a FIFO",
/// "a character device", "a block device", "a socket", "a symbolic link".
pub fn file_kind(meta: &Metadata) -> &'static str {
    let t = meta.file_type();
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt as _;
        if t.is_fifo() {
            return "a FIFO";
        } else if t.is_char_device() {
            return "a character device";
        } else if t.is_block_device() {
            return "a block device";
        } else if t.is_socket() {
            return "a socket";
        }
    }
    if t.is_dir() {
        "a folder"
    } else if t.is_symlink() {
        "a symbolic link"
    } else if t.is_file() {
        "a regular file"
    } else {
        "not a regular file"
    }
}

/// Checks that `path` (links followed) is a regular file, without opening it (a FIFO would
/// block). The error says exactly what was found instead: "no such file", "a folder",
/// "a FIFO", "a character device", "unreadable (permission denied)", …
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// assert_eq!(outfile::regular_file_problem(dir.path()).as_deref(), Some("is a folder"));
/// assert_eq!(outfile::regular_file_problem(&dir.path().join("x")).as_deref(), Some("does not exist"));
/// ```
pub fn regular_file_problem(path: &Path) -> Option<String> {
    match std::fs::metadata(path) {
        Ok(m) if m.is_file() => match std::fs::File::open(path) {
            Ok(_) => None,
            Err(e) => Some(io_problem(&e)),
        },
        Ok(m) => Some(format!("is {}", file_kind(&m))),
        Err(e) => Some(io_problem(&e)),
    }
}

fn io_problem(e: &io::Error) -> String {
    match e.kind() {
        io::ErrorKind::NotFound => "does not exist".into(),
        io::ErrorKind::PermissionDenied => "is unreadable (permission denied)".into(),
        io::ErrorKind::NotADirectory => "does not exist (a parent is not a folder)".into(),
        _ => format!("is unreadable ({e})"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[cfg(unix)]
    #[test]
    fn every_kind_is_named() {
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("pipe");
        assert!(std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success());
        assert_eq!(regular_file_problem(&fifo).as_deref(), Some("is a FIFO"));
        assert_eq!(
            regular_file_problem(Path::new("/dev/null")).as_deref(),
            Some("is a character device")
        );
        assert_eq!(
            regular_file_problem(dir.path()).as_deref(),
            Some("is a folder")
        );
        let file = dir.path().join("f");
        std::fs::write(&file, "x").unwrap();
        assert_eq!(regular_file_problem(&file), None);
        assert_eq!(
            regular_file_problem(&file.join("below")).as_deref(),
            Some("does not exist (a parent is not a folder)")
        );
        let meta = std::fs::symlink_metadata(&file).unwrap();
        assert_eq!(file_kind(&meta), "a regular file");
    }
}
