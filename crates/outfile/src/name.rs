//! The one rule for names that become file or folder names (issue #15, class 1).
//!
//! An identifier read from an input file (a UAV id, …) that firepath turns into a file or
//! folder name must be **1 to 64 characters from `A–Z a–z 0–9 . _ -`, not starting with `.`**
//! (so neither `.` nor `..`, nor a hidden name that could pass for one of our temporary files),
//! and names that become siblings must differ **ignoring ASCII case** (`UAV1` and `uav1` are one
//! folder on a case-insensitive file system). The rule is checked when the input is loaded, so a
//! bad id is refused before any work; writers additionally refuse paths that leave their output
//! folder ([`crate::contained_join`]).

/// Longest allowed name, in characters (= bytes: the alphabet is ASCII).
pub const MAX_NAME_LEN: usize = 64;

/// The rule in words, for messages: "1 to 64 characters from A-Z a-z 0-9 . _ -, not starting
/// with `.`".
pub const NAME_RULE: &str =
    "1 to 64 characters from A-Z a-z 0-9 . _ - (not starting with `.`), usable as a file name";

/// Why a name breaks the rule (the `Display` is the reason, without the name).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum NameError {
    /// The empty string.
    Empty,
    /// Longer than [`MAX_NAME_LEN`] characters.
    TooLong {
        /// Its length in characters.
        chars: usize,
    },
    /// Starts with `.` (includes `.` and `..`).
    LeadingDot,
    /// A character outside the alphabet (`/`, `\`, NUL, space, non-ASCII, …).
    BadChar {
        /// The character.
        c: char,
        /// Its 1-based position in characters.
        position: usize,
    },
}

impl std::fmt::Display for NameError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            NameError::Empty => f.write_str("it is empty"),
            NameError::TooLong { chars } => {
                write!(f, "it has {chars} characters (at most {MAX_NAME_LEN})")
            }
            NameError::LeadingDot => f.write_str("it starts with `.`"),
            NameError::BadChar { c, position } => {
                write!(f, "character {position} is {}", c.escape_default())
            }
        }
    }
}

impl std::error::Error for NameError {}

/// Checks `name` against the rule (module docs).
///
/// ```
/// use outfile::{check_name, NameError};
/// assert!(check_name("uav-1.north_A").is_ok());
/// assert_eq!(check_name(".."), Err(NameError::LeadingDot));
/// assert!(check_name("a/b").is_err());
/// assert!(check_name("Über").is_err());
/// ```
pub fn check_name(name: &str) -> Result<(), NameError> {
    if name.is_empty() {
        return Err(NameError::Empty);
    }
    let chars = name.chars().count();
    if chars > MAX_NAME_LEN {
        return Err(NameError::TooLong { chars });
    }
    if name.starts_with('.') {
        return Err(NameError::LeadingDot);
    }
    if let Some((i, c)) = name
        .chars()
        .enumerate()
        .find(|&(_, c)| !(c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-')))
    {
        return Err(NameError::BadChar { c, position: i + 1 });
    }
    Ok(())
}

/// The first pair `(earlier, later)` of indices whose names are equal ignoring ASCII case.
///
/// ```
/// assert_eq!(outfile::case_collision(&["a", "B", "b"]), Some((1, 2)));
/// assert_eq!(outfile::case_collision(&["a", "b"]), None);
/// ```
pub fn case_collision<S: AsRef<str>>(names: &[S]) -> Option<(usize, usize)> {
    let mut seen = std::collections::HashMap::with_capacity(names.len());
    for (i, n) in names.iter().enumerate() {
        if let Some(&j) = seen.get(&n.as_ref().to_ascii_lowercase()) {
            return Some((j, i));
        }
        seen.insert(n.as_ref().to_ascii_lowercase(), i);
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hostile_names_are_refused_with_the_reason() {
        let long = "a".repeat(65);
        let cases: [(&str, NameError); 9] = [
            ("", NameError::Empty),
            (".", NameError::LeadingDot),
            ("..", NameError::LeadingDot),
            (".hidden", NameError::LeadingDot),
            ("../../etc", NameError::LeadingDot),
            (
                "/abs/path",
                NameError::BadChar {
                    c: '/',
                    position: 1,
                },
            ),
            (
                "a\0b",
                NameError::BadChar {
                    c: '\0',
                    position: 2,
                },
            ),
            (
                "drone é",
                NameError::BadChar {
                    c: ' ',
                    position: 6,
                },
            ),
            (&long, NameError::TooLong { chars: 65 }),
        ];
        for (name, expected) in cases {
            assert_eq!(check_name(name), Err(expected.clone()), "{name:?}");
        }
        assert_eq!(
            check_name("ü").unwrap_err().to_string(),
            "character 1 is \\u{fc}"
        );
        assert_eq!(
            check_name("a\\b").unwrap_err().to_string(),
            "character 2 is \\\\"
        );
        assert!(check_name(&"a".repeat(64)).is_ok());
        assert!(check_name("a..b").is_ok());
        assert!(check_name("-x").is_ok());
    }

    #[test]
    fn collisions_ignore_ascii_case_only() {
        assert_eq!(case_collision(&["uav1", "uav2", "UAV1"]), Some((0, 2)));
        assert_eq!(case_collision::<&str>(&[]), None);
        assert_eq!(case_collision(&["x", "y", "z"]), None);
    }
}
