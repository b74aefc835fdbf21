//! Input rows for `firepath evaluate --scenario`: one decision vector (interleaved
//! `ρ1, ψ1, φ1, ρ2, …`, spec `uav-model.md` §2) or one waypoint path (`x1, y1, z1, x2, …` of the
//! free nodes, in the scenario's input coordinates, z in metres AGL) per line.
//!
//! The format is plain CSV of numbers: commas between values, optional spaces, blank lines and
//! lines starting with `#` ignored, and one optional header line whose fields are all
//! non-numeric (e.g. `r1,psi1,phi1,…`). Every value must be finite; the row length must be
//! `3n`. Out-of-range values are legal (decoding repairs them).

use super::error::ScenarioError;

/// Parses CSV rows of `expected_len` finite numbers. `source_name` names the input in errors.
///
/// ```
/// use uav::scenario::input::parse_rows;
/// let rows = parse_rows("r1,psi1,phi1\n1, 0.5, -2\n\n# note\n3,4,5\n", 3, "in.csv").unwrap();
/// assert_eq!(rows, vec![vec![1.0, 0.5, -2.0], vec![3.0, 4.0, 5.0]]);
/// let err = parse_rows("1,2\n", 3, "in.csv").unwrap_err().to_string();
/// assert!(err.contains("in.csv line 1"), "{err}");
/// ```
pub fn parse_rows(
    text: &str,
    expected_len: usize,
    source_name: &str,
) -> Result<Vec<Vec<f64>>, ScenarioError> {
    let mut rows = Vec::new();
    let mut seen_content = false;
    for (i, raw) in text.lines().enumerate() {
        let line_no = i + 1;
        let line = raw.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        if !seen_content {
            seen_content = true;
            let is_header = fields
                .iter()
                .all(|f| !f.is_empty() && f.parse::<f64>().is_err());
            if is_header {
                if fields.len() != expected_len {
                    return Err(ScenarioError::Input {
                        source_name: source_name.to_string(),
                        line: line_no,
                        what: format!("header has {} columns", fields.len()),
                        expected: format!("{expected_len} columns"),
                    });
                }
                continue;
            }
        }
        if fields.len() != expected_len {
            return Err(ScenarioError::Input {
                source_name: source_name.to_string(),
                line: line_no,
                what: format!("{} values", fields.len()),
                expected: format!("{expected_len} comma-separated values (3 per free node)"),
            });
        }
        let mut row = Vec::with_capacity(expected_len);
        for (c, f) in fields.iter().enumerate() {
            let v: f64 = f.parse().map_err(|_| ScenarioError::Input {
                source_name: source_name.to_string(),
                line: line_no,
                what: format!("column {} is `{f}`", c + 1),
                expected: "a number".to_string(),
            })?;
            if !v.is_finite() {
                return Err(ScenarioError::Input {
                    source_name: source_name.to_string(),
                    line: line_no,
                    what: format!("column {} is {v}", c + 1),
                    expected: "a finite number".to_string(),
                });
            }
            row.push(v);
        }
        rows.push(row);
    }
    if rows.is_empty() {
        return Err(ScenarioError::Input {
            source_name: source_name.to_string(),
            line: text.lines().count().max(1),
            what: "no data rows".to_string(),
            expected: format!("at least one row of {expected_len} values"),
        });
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_bad_values_with_line_and_column() {
        let e = parse_rows("1,2,3\n1,x,3\n", 3, "f.csv")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("f.csv line 2") && e.contains("column 2 is `x`"),
            "{e}"
        );
        let e = parse_rows("1,2,inf\n", 3, "f.csv").unwrap_err().to_string();
        assert!(e.contains("finite"), "{e}");
        let e = parse_rows("NaN,2,3\n", 3, "f.csv").unwrap_err().to_string();
        assert!(e.contains("line 1"), "{e}");
        let e = parse_rows("# only a comment\n", 3, "f.csv")
            .unwrap_err()
            .to_string();
        assert!(e.contains("no data rows"), "{e}");
        let e = parse_rows("a,b\n1,2,3\n", 3, "f.csv")
            .unwrap_err()
            .to_string();
        assert!(e.contains("header has 2 columns"), "{e}");
    }

    #[test]
    fn header_only_on_the_first_content_line() {
        let e = parse_rows("1,2,3\na,b,c\n", 3, "f.csv")
            .unwrap_err()
            .to_string();
        assert!(e.contains("line 2"), "{e}");
        let rows = parse_rows(" 1e3 , -0.5,2 \r\n", 3, "f.csv").unwrap();
        assert_eq!(rows, vec![vec![1000.0, -0.5, 2.0]]);
    }
}
