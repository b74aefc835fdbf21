//! `firepath plan` under a pseudo-terminal (issue #17, "Done when"): at 80 and 120 columns no
//! line of the run — progress bars, summary tables, notes, warnings, next steps — is wider than
//! the terminal (so none wraps), and the run ends with the next steps: the report to open and
//! the files to fly with their programs. The pseudo-terminal is util-linux `script`.

mod common;

use std::process::Command;

/// Removes ANSI escape sequences (CSI `ESC [ … letter` and two-byte `ESC x`).
fn strip_ansi(s: &str) -> String {
    let mut out = String::new();
    let mut chars = s.chars().peekable();
    while let Some(c) = chars.next() {
        if c != '\u{1b}' {
            out.push(c);
            continue;
        }
        if chars.peek() == Some(&'[') {
            chars.next();
            for d in chars.by_ref() {
                if d.is_ascii_alphabetic() || d == '~' {
                    break;
                }
            }
        } else {
            chars.next();
        }
    }
    out
}

fn quote(s: &str) -> String {
    format!("'{}'", s.replace('\'', "'\\''"))
}

#[test]
fn no_line_wraps_at_80_and_120_columns_and_next_steps_follow() {
    if Command::new("script").arg("--version").output().is_err() {
        assert!(
            std::env::var_os("CI").is_none(),
            "util-linux `script` is needed for the pseudo-terminal test"
        );
        eprintln!("skipped: no `script` (util-linux) for a pseudo-terminal");
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    for cols in [80usize, 120] {
        let out = dir.path().join(format!("run-{cols}"));
        let inner = format!(
            "stty cols {cols} rows 40; exec {} plan --population 12 --iterations 6 --seed 4 \
             --out {}",
            quote(env!("CARGO_BIN_EXE_firepath")),
            quote(out.to_str().unwrap())
        );
        let run = Command::new("script")
            .args(["-qec", &inner, "/dev/null"])
            .env_remove("FIREPATH_DEM")
            .env("TERM", "xterm")
            .output()
            .unwrap();
        let raw = String::from_utf8_lossy(&run.stdout).to_string();
        assert!(run.status.success(), "{cols} columns: {raw}");
        let text = strip_ansi(&raw);
        // Every stretch between carriage returns and newlines is what one terminal line shows.
        for segment in text.split(['\r', '\n']) {
            assert!(
                segment.chars().count() <= cols,
                "{cols} columns: a {}-character line wraps: {segment:?}",
                segment.chars().count()
            );
        }
        let lines: Vec<&str> = text
            .split(['\r', '\n'])
            .filter(|l| !l.trim().is_empty())
            .collect();
        assert!(
            lines.iter().any(|l| l.starts_with("uav1 (1/2) [")),
            "a progress bar naming the UAV and its turn: {text}"
        );
        assert!(
            lines.iter().any(|l| l.contains("uav2 waits")),
            "the waiting UAV is named: {text}"
        );
        let report = out.join("report.html");
        let open = format!("open {}", report.display());
        let k = lines
            .iter()
            .position(|l| *l == open)
            .unwrap_or_else(|| panic!("{cols}: no `{open}` line: {text}"));
        assert!(report.is_file());
        assert!(lines[k - 1].starts_with("wrote "), "{text}");
        assert_eq!(
            lines[k + 1],
            "fly: uav1/uav1.plan (QGroundControl) · uav1/uav1.waypoints (Mission Planner)"
                .to_string()
                + if cols >= 108 {
                    " · uav1/uav1.kmz (DJI Pilot 2)"
                } else {
                    ""
                },
            "{text}"
        );
        assert!(out.join("uav1/uav1.kmz").is_file());
        assert!(text.contains("UAV   Pareto  feasible  length m"), "{text}");
    }
}
