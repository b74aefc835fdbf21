//! Numeric CSV matrices: the decision-vector and objective files of
//! `firepath evaluate` and `firepath metrics`, in the format of
//! `shared/data/pf/README.md` (one point per line, comma-separated, no
//! header).
//!
//! Reading: blank lines are skipped; every other line must hold the same
//! number of cells, each a finite decimal number (whitespace around a cell
//! is ignored). Any deviation is an error naming the file, the 1-based
//! line and column and the bad cell, so the user can fix the file without
//! guessing. Writing: one row per line, every value in Rust's shortest
//! round-trip form (at most 17 significant digits, parsing back to the same
//! `f64`), files replaced atomically (temporary file in the same folder,
//! then rename).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use thiserror::Error;

/// Why a matrix file could not be read or written.
#[derive(Debug, Error)]
pub enum CsvError {
    /// The file could not be opened or read.
    #[error("cannot read {}: {error}", path.display())]
    Read {
        path: PathBuf,
        error: std::io::Error,
    },
    /// The file could not be written (`outfile`'s message names the path).
    #[error("{error}")]
    Write {
        path: PathBuf,
        error: std::io::Error,
    },
    /// The file is larger than [`CsvLimits::max_bytes`]; refused before reading it.
    #[error(
        "{}: file is larger than the limit of {max_bytes} bytes; raise the limit `csv_bytes` to \
         accept it (firepath: `--limit csv_bytes=N`)",
        path.display()
    )]
    TooLarge { path: PathBuf, max_bytes: u64 },
    /// No non-blank line.
    #[error("{}: no data rows (the file is empty or blank); expected lines of comma-separated numbers", path.display())]
    Empty { path: PathBuf },
    /// A cell is empty (e.g. `1,,2` or a trailing comma).
    #[error("{}: line {line}, column {column}: empty cell; expected a number", path.display())]
    EmptyCell {
        path: PathBuf,
        line: usize,
        column: usize,
    },
    /// A cell does not parse as a number.
    #[error("{}: line {line}, column {column}: `{cell}` is not a number", path.display())]
    NotANumber {
        path: PathBuf,
        line: usize,
        column: usize,
        cell: String,
    },
    /// A cell is NaN or infinite.
    #[error("{}: line {line}, column {column}: `{cell}` is not finite; expected a finite number", path.display())]
    NonFinite {
        path: PathBuf,
        line: usize,
        column: usize,
        cell: String,
    },
    /// A line has a different number of cells than required.
    #[error("{}: line {line} has {}; expected {expected} ({why})", path.display(), values(*found))]
    ColumnCount {
        path: PathBuf,
        line: usize,
        found: usize,
        expected: usize,
        why: String,
    },
}

/// `"1 value"`, `"3 values"`.
pub fn values(n: usize) -> String {
    if n == 1 {
        "1 value".to_string()
    } else {
        format!("{n} values")
    }
}

/// The column count a reader requires, and why (for the message).
#[derive(Debug, Clone)]
pub struct Width {
    /// Required number of cells per line.
    pub columns: usize,
    /// What the columns are, e.g. `"the 30 decision variables of UF3"`.
    pub why: String,
}

/// A matrix read from a file: its rows and the line each came from.
#[derive(Debug, Clone, PartialEq)]
pub struct Matrix {
    /// The file it was read from.
    pub path: PathBuf,
    /// One row per non-blank line, all of the same length.
    pub rows: Vec<Vec<f64>>,
    /// The 1-based line number of each row (blank lines are skipped).
    pub lines: Vec<usize>,
}

/// How large a file [`read_matrix_with`] accepts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CsvLimits {
    /// Largest file, bytes (256 MiB: about ten million values); the CLI's limit `csv_bytes`.
    pub max_bytes: u64,
}

impl Default for CsvLimits {
    fn default() -> Self {
        Self {
            max_bytes: 256 << 20,
        }
    }
}

/// Reads the matrix in `path` under the default [`CsvLimits`]. With
/// `width`, every line must have `width.columns` cells; without, every line
/// must match the first.
pub fn read_matrix(path: &Path, width: Option<&Width>) -> Result<Matrix, CsvError> {
    read_matrix_with(path, width, &CsvLimits::default())
}

/// [`read_matrix`] under explicit limits. The size is checked before reading
/// and again while reading, so a file that grows, or a device such as
/// `/dev/zero` that reports no size, cannot make it read without bound. Pipes
/// are read on purpose (`--input /dev/stdin`): opening a FIFO waits for its
/// writer, as any Unix reader does.
pub fn read_matrix_with(
    path: &Path,
    width: Option<&Width>,
    limits: &CsvLimits,
) -> Result<Matrix, CsvError> {
    use std::io::Read as _;
    let read_err = |error| CsvError::Read {
        path: path.to_path_buf(),
        error,
    };
    let too_large = || CsvError::TooLarge {
        path: path.to_path_buf(),
        max_bytes: limits.max_bytes,
    };
    let file = std::fs::File::open(path).map_err(read_err)?;
    let meta = file.metadata().map_err(read_err)?;
    if meta.is_dir() {
        return Err(read_err(std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            "it is a folder; expected a CSV file",
        )));
    }
    if meta.len() > limits.max_bytes {
        return Err(too_large());
    }
    let mut text = String::new();
    file.take(limits.max_bytes.saturating_add(1))
        .read_to_string(&mut text)
        .map_err(read_err)?;
    if text.len() as u64 > limits.max_bytes {
        return Err(too_large());
    }
    parse_matrix(&text, path, width)
}

/// The rows of a matrix file one at a time, in memory independent of the file's size (for
/// `firepath evaluate`, whose output row depends only on its input row). Same format, checks
/// and [`CsvLimits`] as [`read_matrix_with`]: each item is `(line, row)`; a bad line is an
/// error item, after which the iteration ends; a file without rows ends with
/// [`CsvError::Empty`].
#[derive(Debug)]
pub struct RowReader {
    path: PathBuf,
    reader: std::io::BufReader<std::io::Take<std::fs::File>>,
    width: Option<Width>,
    max_bytes: u64,
    read_bytes: u64,
    line: usize,
    columns: Option<(usize, usize)>,
    buffer: String,
    done: bool,
}

impl RowReader {
    /// Opens `path` (a regular file or a pipe; not a folder) under `limits`.
    pub fn open(path: &Path, width: Option<&Width>, limits: &CsvLimits) -> Result<Self, CsvError> {
        use std::io::Read as _;
        let read_err = |error| CsvError::Read {
            path: path.to_path_buf(),
            error,
        };
        let file = std::fs::File::open(path).map_err(read_err)?;
        let meta = file.metadata().map_err(read_err)?;
        if meta.is_dir() {
            return Err(read_err(std::io::Error::new(
                std::io::ErrorKind::InvalidInput,
                "it is a folder; expected a CSV file",
            )));
        }
        if meta.len() > limits.max_bytes {
            return Err(CsvError::TooLarge {
                path: path.to_path_buf(),
                max_bytes: limits.max_bytes,
            });
        }
        Ok(Self {
            path: path.to_path_buf(),
            reader: std::io::BufReader::new(file.take(limits.max_bytes.saturating_add(1))),
            width: width.cloned(),
            max_bytes: limits.max_bytes,
            read_bytes: 0,
            line: 0,
            columns: None,
            buffer: String::new(),
            done: false,
        })
    }

    /// The file being read.
    pub fn path(&self) -> &Path {
        &self.path
    }

    fn next_row(&mut self) -> Result<Option<(usize, Vec<f64>)>, CsvError> {
        use std::io::BufRead as _;
        loop {
            self.buffer.clear();
            let n = self
                .reader
                .read_line(&mut self.buffer)
                .map_err(|error| CsvError::Read {
                    path: self.path.clone(),
                    error,
                })?;
            self.read_bytes += n as u64;
            if self.read_bytes > self.max_bytes {
                return Err(CsvError::TooLarge {
                    path: self.path.clone(),
                    max_bytes: self.max_bytes,
                });
            }
            if n == 0 {
                return match self.columns {
                    None => Err(CsvError::Empty {
                        path: self.path.clone(),
                    }),
                    Some(_) => Ok(None),
                };
            }
            self.line += 1;
            let mut raw = self.buffer.trim_end_matches(['\n', '\r']);
            if self.line == 1 {
                raw = raw.strip_prefix('\u{feff}').unwrap_or(raw);
            }
            if raw.trim().is_empty() {
                continue;
            }
            let row = parse_row(raw, &self.path, self.line)?;
            let expected = match (&self.width, self.columns) {
                (Some(w), _) => w.columns,
                (None, Some((cols, _))) => cols,
                (None, None) => row.len(),
            };
            if row.len() != expected {
                return Err(CsvError::ColumnCount {
                    path: self.path.clone(),
                    line: self.line,
                    found: row.len(),
                    expected,
                    why: match (&self.width, self.columns) {
                        (Some(w), _) => w.why.clone(),
                        (None, Some((_, first))) => format!("as on line {first}"),
                        (None, None) => String::new(),
                    },
                });
            }
            if self.columns.is_none() {
                self.columns = Some((row.len(), self.line));
            }
            return Ok(Some((self.line, row)));
        }
    }
}

impl Iterator for RowReader {
    type Item = Result<(usize, Vec<f64>), CsvError>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.done {
            return None;
        }
        match self.next_row() {
            Ok(Some(row)) => Some(Ok(row)),
            Ok(None) => {
                self.done = true;
                None
            }
            Err(e) => {
                self.done = true;
                Some(Err(e))
            }
        }
    }
}

/// Parses `text` as if read from `path` (see [`read_matrix`]).
pub fn parse_matrix(text: &str, path: &Path, width: Option<&Width>) -> Result<Matrix, CsvError> {
    let mut rows: Vec<Vec<f64>> = Vec::new();
    let mut lines = Vec::new();
    let mut first_line = 0;
    // A byte-order mark (spreadsheet exports) is not part of the first cell.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    for (index, raw) in text.lines().enumerate() {
        let line = index + 1;
        if raw.trim().is_empty() {
            continue;
        }
        let row = parse_row(raw, path, line)?;
        let expected = match (width, rows.first()) {
            (Some(w), _) => w.columns,
            (None, Some(first)) => first.len(),
            (None, None) => row.len(),
        };
        if row.len() != expected {
            return Err(CsvError::ColumnCount {
                path: path.to_path_buf(),
                line,
                found: row.len(),
                expected,
                why: match width {
                    Some(w) => w.why.clone(),
                    None => format!("as on line {first_line}"),
                },
            });
        }
        if rows.is_empty() {
            first_line = line;
        }
        rows.push(row);
        lines.push(line);
    }
    if rows.is_empty() {
        return Err(CsvError::Empty {
            path: path.to_path_buf(),
        });
    }
    Ok(Matrix {
        path: path.to_path_buf(),
        rows,
        lines,
    })
}

fn parse_row(raw: &str, path: &Path, line: usize) -> Result<Vec<f64>, CsvError> {
    raw.split(',')
        .enumerate()
        .map(|(index, cell)| {
            let column = index + 1;
            let cell = cell.trim();
            if cell.is_empty() {
                return Err(CsvError::EmptyCell {
                    path: path.to_path_buf(),
                    line,
                    column,
                });
            }
            let value: f64 = cell.parse().map_err(|_| CsvError::NotANumber {
                path: path.to_path_buf(),
                line,
                column,
                cell: cell.to_string(),
            })?;
            if !value.is_finite() {
                return Err(CsvError::NonFinite {
                    path: path.to_path_buf(),
                    line,
                    column,
                    cell: cell.to_string(),
                });
            }
            Ok(value)
        })
        .collect()
}

/// The rows as CSV text, one line each, values in shortest round-trip form.
pub fn format_matrix<R: AsRef<[f64]>>(rows: &[R]) -> String {
    let mut out = String::new();
    for row in rows {
        for (k, value) in row.as_ref().iter().enumerate() {
            if k > 0 {
                out.push(',');
            }
            // `{:?}` is the shortest representation that parses back to the
            // same f64 (≤ 17 significant digits), with an exponent for very
            // large or small magnitudes instead of hundreds of zeros.
            let _ = write!(out, "{value:?}");
        }
        out.push('\n');
    }
    out
}

/// Writes the rows to `path` atomically through the shared `outfile`
/// crate: a temporary file in the same folder, synced, then renamed over
/// `path`.
pub fn write_matrix<R: AsRef<[f64]>>(path: &Path, rows: &[R]) -> Result<(), CsvError> {
    outfile::write_atomic(path, format_matrix(rows)).map_err(|error| CsvError::Write {
        path: path.to_path_buf(),
        error,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Matrix, CsvError> {
        parse_matrix(text, Path::new("X.csv"), None)
    }

    #[test]
    fn parses_and_skips_blank_lines() {
        let m = parse("\u{feff}1,2\n\n 3 , -4e-3 \r\n\n").unwrap();
        assert_eq!(m.rows, vec![vec![1.0, 2.0], vec![3.0, -0.004]]);
        assert_eq!(m.lines, vec![1, 3]);
    }

    #[test]
    fn errors_name_file_line_column_and_cell() {
        let e = parse("1,2\n3,abc\n").unwrap_err().to_string();
        assert_eq!(e, "X.csv: line 2, column 2: `abc` is not a number");
        let e = parse("1,2\n\n3,NaN\n").unwrap_err().to_string();
        assert_eq!(
            e,
            "X.csv: line 3, column 2: `NaN` is not finite; expected a finite number"
        );
        let e = parse("1,2\n3,inf\n").unwrap_err().to_string();
        assert!(e.contains("line 2, column 2: `inf` is not finite"), "{e}");
        let e = parse("1,2,\n").unwrap_err().to_string();
        assert_eq!(e, "X.csv: line 1, column 3: empty cell; expected a number");
        let e = parse("\n1,2\n3\n").unwrap_err().to_string();
        assert_eq!(e, "X.csv: line 3 has 1 value; expected 2 (as on line 2)");
        let e = parse(" \n\n").unwrap_err().to_string();
        assert!(e.starts_with("X.csv: no data rows"), "{e}");
        let width = Width {
            columns: 3,
            why: "the 3 decision variables of UF1".into(),
        };
        let e = parse_matrix("1,2\n", Path::new("X.csv"), Some(&width))
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "X.csv: line 1 has 2 values; expected 3 (the 3 decision variables of UF1)"
        );
    }

    #[test]
    fn formatting_round_trips_bit_for_bit() {
        let rows = vec![
            vec![0.1, 1.0 / 3.0, -0.0],
            vec![1e-300, 6.02214076e23, f64::MIN_POSITIVE],
        ];
        let text = format_matrix(&rows);
        assert!(text.starts_with("0.1,0.3333333333333333,-0.0\n"), "{text}");
        let back = parse(&text).unwrap();
        for (a, b) in back.rows.iter().flatten().zip(rows.iter().flatten()) {
            assert_eq!(a.to_bits(), b.to_bits());
        }
    }

    #[test]
    fn files_over_the_byte_limit_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("X.csv");
        std::fs::write(&path, "1,2\n3,4\n").unwrap();
        let tight = CsvLimits { max_bytes: 7 };
        let e = read_matrix_with(&path, None, &tight)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("X.csv: file is larger than the limit of 7 bytes"),
            "{e}"
        );
        assert!(e.contains("`--limit csv_bytes=N`"), "{e}");
        let exact = CsvLimits { max_bytes: 8 };
        assert_eq!(read_matrix_with(&path, None, &exact).unwrap().rows.len(), 2);
        let e = read_matrix(dir.path(), None).unwrap_err().to_string();
        assert!(e.contains("it is a folder"), "{e}");
    }

    #[cfg(unix)]
    #[test]
    fn an_endless_device_stops_at_the_limit() {
        let tight = CsvLimits { max_bytes: 1 << 16 };
        let e = read_matrix_with(Path::new("/dev/zero"), None, &tight)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("/dev/zero: file is larger than the limit"),
            "{e}"
        );
    }

    /// Pipes are accepted on purpose (`--input /dev/stdin`), and read under the same limit.
    #[cfg(unix)]
    #[test]
    fn a_pipe_is_read_and_bounded_like_a_file() {
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("pipe");
        let made = std::process::Command::new("mkfifo").arg(&fifo).status();
        assert!(made.is_ok_and(|s| s.success()), "mkfifo failed");
        let writer = |text: String| {
            let fifo = fifo.clone();
            // The write fails with a broken pipe once the reader stops at its limit.
            std::thread::spawn(move || {
                let _ = std::fs::write(fifo, text);
            })
        };
        let w = writer("1,2\n3,4\n".into());
        let m = read_matrix_with(&fifo, None, &CsvLimits::default()).unwrap();
        w.join().unwrap();
        assert_eq!(m.rows, vec![vec![1.0, 2.0], vec![3.0, 4.0]]);
        let w = writer("1,2\n".repeat(100_000));
        let e = read_matrix_with(&fifo, None, &CsvLimits { max_bytes: 1000 })
            .unwrap_err()
            .to_string();
        w.join().unwrap();
        assert!(
            e.contains("pipe: file is larger than the limit of 1000 bytes"),
            "{e}"
        );
    }

    #[test]
    fn write_replaces_the_file_atomically() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("F.csv");
        std::fs::write(&path, "old\n").unwrap();
        write_matrix(&path, &[[1.5, 2.0]]).unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "1.5,2.0\n");
        // Only the target remains: the temporary file was renamed.
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
        let missing = dir.path().join("no/such/dir/F.csv");
        let e = write_matrix(&missing, &[[1.0]]).unwrap_err().to_string();
        assert!(e.starts_with("cannot write "), "{e}");
    }
}
