//! Fuzzes `pareto::csv_matrix::parse_matrix`, the numeric CSV reader of `firepath evaluate`
//! and `firepath metrics`. Byte 0 picks the required width (`None`, or 0–6 columns); the rest,
//! when valid UTF-8, is the file text (`read_matrix` refuses invalid UTF-8 before parsing).
//!
//! Properties: a successful parse has at least one row, every row of the required (or the
//! first row's) width, finite values, one strictly increasing 1-based line number per row;
//! `format_matrix` of the rows parses back to the same values bit for bit and formats to the
//! same text again; every error message names the path given.

#![no_main]

use std::path::Path;

use libfuzzer_sys::fuzz_target;
use pareto::csv_matrix::{format_matrix, parse_matrix, Width};

const PATH: &str = "fuzz-input.csv";

fuzz_target!(|data: &[u8]| {
    let Some((&w, rest)) = data.split_first() else {
        return;
    };
    let Ok(text) = std::str::from_utf8(rest) else {
        return;
    };
    let width = (w & 7 != 7).then(|| Width {
        columns: usize::from(w & 7),
        why: "fuzzed width".into(),
    });
    let path = Path::new(PATH);
    match parse_matrix(text, path, width.as_ref()) {
        Ok(m) => {
            assert!(!m.rows.is_empty());
            assert_eq!(m.rows.len(), m.lines.len());
            let cols = width.as_ref().map_or(m.rows[0].len(), |w| w.columns);
            assert!(m.rows.iter().all(|r| r.len() == cols));
            assert!(m.rows.iter().flatten().all(|v| v.is_finite()));
            assert!(m.lines[0] >= 1 && m.lines.windows(2).all(|p| p[0] < p[1]));
            assert!(*m.lines.last().unwrap() <= text.lines().count());
            let out = format_matrix(&m.rows);
            let back = parse_matrix(&out, path, width.as_ref())
                .unwrap_or_else(|e| panic!("formatted rows do not parse back: {e}\n{out}"));
            let bits = |rows: &[Vec<f64>]| -> Vec<Vec<u64>> {
                rows.iter()
                    .map(|r| r.iter().map(|v| v.to_bits()).collect())
                    .collect()
            };
            assert_eq!(bits(&back.rows), bits(&m.rows), "round trip changed values");
            assert_eq!(format_matrix(&back.rows), out, "formatting is not stable");
        }
        Err(e) => {
            let msg = e.to_string();
            assert!(msg.contains(PATH), "error does not name the file: {msg}");
        }
    }
});
