//! Crash safety of the files `firepath` writes (issue #6, hardening): a `bench` campaign
//! SIGKILLed several times (after seeded delays, each once at least one new run is on disk)
//! and then rerun to completion gives the uninterrupted campaign's `summary.csv` (every
//! value but the `seconds` rows), and no file it leaves is truncated; a `plan` SIGKILLed
//! mid-run leaves only complete files. `lab` writes `RUN<run>.json` last as a run's
//! completion marker and every file through `outfile` (temp file + rename); temporaries
//! (`.NAME.PID.N.tmp`) may survive a kill, so they are the only files not checked.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use moo::rng::splitmix64;

/// Seed of the kill delays (fixed, so a failure reproduces).
const SEED: u64 = 0x6b69_6c6c;

fn bench_command(out: &Path) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_firepath"));
    c.args(["bench", "--problems", "ZDT1,UF1"])
        .args(["--algorithms", "nsga2,random-search"])
        .args([
            "--runs",
            "6",
            "--evaluations",
            "3000",
            "--jobs",
            "1",
            "--out",
        ])
        .arg(out)
        .stdout(Stdio::null())
        .stderr(Stdio::piped());
    c
}

/// Seeded delay number `i`, in `0..max_ms` milliseconds.
fn delay(i: u64, max_ms: u64) -> Duration {
    Duration::from_millis(splitmix64(SEED.wrapping_add(i)) % max_ms)
}

/// Every file under `dir`, recursively, sorted.
fn files_under(dir: &Path) -> Vec<PathBuf> {
    let mut files = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        for e in entries {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                files.push(p);
            }
        }
    }
    files.sort();
    files
}

fn is_temporary(p: &Path) -> bool {
    let name = p.file_name().unwrap().to_string_lossy();
    name.starts_with('.') && name.ends_with(".tmp")
}

fn run_records(dir: &Path) -> usize {
    files_under(dir)
        .iter()
        .filter(|p| {
            let n = p.file_name().unwrap().to_string_lossy();
            n.starts_with("RUN") && n.ends_with(".json")
        })
        .count()
}

/// The number of fields of a CSV line (double quotes protect commas).
fn csv_fields(line: &str) -> usize {
    let mut quoted = false;
    let mut fields = 1;
    for c in line.chars() {
        match c {
            '"' => quoted = !quoted,
            ',' if !quoted => fields += 1,
            _ => {}
        }
    }
    fields
}

/// Panics naming `path` unless the file is complete for its kind.
fn assert_complete(path: &Path) {
    let what = path.display();
    let bytes = std::fs::read(path).unwrap();
    if path.extension().is_some_and(|e| e == "kmz") {
        // A DJI .kmz is a ZIP: complete when both WPML documents read back.
        mission::dji_kmz::read_dji_kmz(&bytes, &what.to_string())
            .unwrap_or_else(|e| panic!("{what}: incomplete: {e}"));
        return;
    }
    let text = String::from_utf8(bytes).unwrap_or_else(|_| panic!("{what}: not UTF-8"));
    assert!(!text.is_empty(), "{what}: empty");
    let name = path.file_name().unwrap().to_string_lossy().into_owned();
    let ext = path
        .extension()
        .map_or(String::new(), |e| e.to_string_lossy().into_owned());
    match ext.as_str() {
        "json" | "plan" | "geojson" => {
            serde_json::from_str::<serde_json::Value>(&text)
                .unwrap_or_else(|e| panic!("{what}: not complete JSON: {e}"));
        }
        "csv" => {
            assert!(text.ends_with('\n'), "{what}: last line unterminated");
            let lines: Vec<&str> = text.lines().collect();
            let width = csv_fields(lines[0]);
            for (i, l) in lines.iter().enumerate() {
                assert_eq!(
                    csv_fields(l),
                    width,
                    "{what}: line {} has another width",
                    i + 1
                );
            }
            // The lab's FUN/VAR matrices are bare numbers.
            if name.starts_with("FUN") || name.starts_with("VAR") {
                for l in &lines {
                    for v in l.split(',') {
                        assert!(v.trim().parse::<f64>().is_ok(), "{what}: `{v}` in `{l}`");
                    }
                }
            }
        }
        "md" => assert!(text.ends_with('\n'), "{what}: last line unterminated"),
        "svg" => assert!(text.trim_end().ends_with("</svg>"), "{what}: truncated"),
        "kml" => assert!(text.trim_end().ends_with("</kml>"), "{what}: truncated"),
        "html" => assert!(text.trim_end().ends_with("</html>"), "{what}: truncated"),
        "waypoints" => {
            let mut lines = text.lines();
            assert_eq!(lines.next(), Some("QGC WPL 110"), "{what}: header");
            for l in lines {
                assert_eq!(l.split('\t').count(), 12, "{what}: `{l}`");
            }
            assert!(text.ends_with('\n'), "{what}: last line unterminated");
        }
        _ => panic!("{what}: unexpected file (no completeness check for it)"),
    }
}

fn assert_no_truncated_file(dir: &Path) {
    for f in files_under(dir) {
        if !is_temporary(&f) {
            assert_complete(&f);
        }
    }
}

/// Kills `child` unless it already ended; true if it was still running.
fn kill(child: &mut Child) -> bool {
    let running = child.try_wait().unwrap().is_none();
    if running {
        child.kill().unwrap();
    }
    child.wait().unwrap();
    running
}

fn summary_without_seconds(dir: &Path) -> Vec<String> {
    std::fs::read_to_string(dir.join("summary.csv"))
        .unwrap()
        .lines()
        .filter(|l| !l.contains(",seconds,"))
        .map(String::from)
        .collect()
}

#[test]
fn a_killed_bench_campaign_resumes_to_the_uninterrupted_summary() {
    let tmp = tempfile::tempdir().unwrap();
    let reference = tmp.path().join("reference");
    let reference_started = Instant::now();
    let out = bench_command(&reference).output().unwrap();
    // Kill delays scale with the machine's speed: at most a tenth of the whole campaign, so a
    // fast machine cannot finish every run inside one delay and leave nothing to interrupt.
    let max_delay_ms = (reference_started.elapsed().as_millis() as u64 / 10).clamp(1, 100);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let total = run_records(&reference);
    assert_eq!(total, 24);

    let dir = tmp.path().join("killed");
    let mut interrupted = 0;
    for round in 0..3 {
        let before = run_records(&dir);
        let mut child = bench_command(&dir).spawn().unwrap();
        let started = Instant::now();
        // Wait for a new finished run (or the end), then a seeded extra delay.
        while run_records(&dir) <= before && child.try_wait().unwrap().is_none() {
            assert!(
                started.elapsed() < Duration::from_secs(5),
                "no run finished"
            );
            std::thread::sleep(Duration::from_millis(2));
        }
        std::thread::sleep(delay(round, max_delay_ms));
        if kill(&mut child) {
            interrupted += 1;
        }
        assert_no_truncated_file(&dir);
    }
    let done_before = run_records(&dir);
    assert!(
        interrupted >= 1 && done_before < total,
        "no kill interrupted the campaign ({interrupted} kills, {done_before} runs done)"
    );

    let out = bench_command(&dir).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(
        stderr.contains(&format!("{done_before} were already finished")),
        "resumed runs were recomputed: {stderr}"
    );
    assert_eq!(run_records(&dir), total);
    assert_eq!(
        summary_without_seconds(&dir),
        summary_without_seconds(&reference)
    );
    assert_no_truncated_file(&dir);
    assert_no_truncated_file(&reference);
}

#[test]
fn a_killed_plan_leaves_only_complete_files() {
    let tmp = tempfile::tempdir().unwrap();
    let mut killed_with_files = 0;
    for round in 0..4 {
        let dir = tmp.path().join(format!("plan{round}"));
        let mut child = Command::new(env!("CARGO_BIN_EXE_firepath"))
            .args(["plan", "--out"])
            .arg(&dir)
            .current_dir(tmp.path())
            .env_remove("FIREPATH_DEM")
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        let started = Instant::now();
        // The folder is claimed (`.planN.claim` beside it) once the scenario is loaded, before
        // planning; the files are staged in a hidden sibling and moved in at the end.
        let claim = tmp.path().join(format!(".plan{round}.claim"));
        while !claim.exists() && !dir.exists() && child.try_wait().unwrap().is_none() {
            assert!(
                started.elapsed() < Duration::from_secs(5),
                "no output folder"
            );
            std::thread::sleep(Duration::from_millis(1));
        }
        std::thread::sleep(delay(100 + round, 100 + 150 * round));
        let was_running = kill(&mut child);
        assert_no_truncated_file(&dir);
        eprintln!(
            "plan kill {round}: running {was_running}, {} file(s) left",
            files_under(&dir).len()
        );
        if was_running && !files_under(&dir).is_empty() {
            killed_with_files += 1;
        }
        // All or nothing: a killed run shows no output folder, or a finished one.
        if dir.exists() {
            assert!(dir.join("run.json").exists(), "partial folder {dir:?}");
        }
    }
    // A rerun into a killed run's folder claims it and removes the stale staging folders.
    let again = tmp.path().join("plan0");
    if !again.exists() {
        let out = Command::new(env!("CARGO_BIN_EXE_firepath"))
            .args(["plan", "--figures", "none", "--out"])
            .arg(&again)
            .current_dir(tmp.path())
            .env_remove("FIREPATH_DEM")
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let stale: Vec<_> = std::fs::read_dir(tmp.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| n.starts_with(".plan0.") && n.ends_with(".staging"))
            .collect();
        assert!(stale.is_empty(), "{stale:?}");
    }
    // Not asserted (timing-dependent): how many kills landed while files were being written.
    eprintln!("{killed_with_files} of 4 kills left a partial folder");
    // An uninterrupted plan's files pass the same checks (the checks are not vacuous).
    let full = tmp.path().join("full");
    let out = Command::new(env!("CARGO_BIN_EXE_firepath"))
        .args(["plan", "--out"])
        .arg(&full)
        .current_dir(tmp.path())
        .env_remove("FIREPATH_DEM")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let files = files_under(&full);
    assert!(files.len() >= 10, "{files:?}");
    assert_no_truncated_file(&full);
}

/// Sends `signal` (`TERM`, `INT`) to `child` unless it already ended; true if it was running.
fn signal(child: &mut Child, signal: &str) -> bool {
    if child.try_wait().unwrap().is_some() {
        return false;
    }
    let sent = Command::new("kill")
        .args([format!("-{signal}"), child.id().to_string()])
        .status()
        .unwrap();
    assert!(sent.success(), "kill -{signal} failed");
    true
}

/// SIGTERM / SIGINT at seeded moments (issue #15, class 6): the campaign stops at the next safe
/// point with one `error: cancelled …` line, leaves no temporary file and no truncated file,
/// and a rerun resumes to the uninterrupted summary.
#[test]
fn a_signalled_bench_campaign_stops_cleanly_and_resumes() {
    let tmp = tempfile::tempdir().unwrap();
    let reference = tmp.path().join("reference");
    let reference_started = Instant::now();
    let out = bench_command(&reference).output().unwrap();
    let max_delay_ms = (reference_started.elapsed().as_millis() as u64 / 10).clamp(1, 100);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let total = run_records(&reference);

    let dir = tmp.path().join("signalled");
    let mut cancelled = 0;
    for round in 0..4 {
        let before = run_records(&dir);
        let mut child = bench_command(&dir).spawn().unwrap();
        let started = Instant::now();
        while run_records(&dir) <= before && child.try_wait().unwrap().is_none() {
            assert!(
                started.elapsed() < Duration::from_secs(5),
                "no run finished"
            );
            std::thread::sleep(Duration::from_millis(2));
        }
        std::thread::sleep(delay(50 + round, max_delay_ms));
        let which = if round % 2 == 0 { "TERM" } else { "INT" };
        let was_running = signal(&mut child, which);
        let out = child.wait_with_output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        let code = out
            .status
            .code()
            .expect("ended by itself, not by the signal");
        if was_running && code == 2 {
            cancelled += 1;
            let last = stderr.lines().last().unwrap_or_default();
            assert!(
                last.starts_with("error: cancelled: "),
                "SIG{which}: {stderr}"
            );
        } else {
            assert_eq!(code, 0, "SIG{which}: {stderr}");
        }
        let temporaries: Vec<_> = files_under(&dir)
            .into_iter()
            .filter(|p| is_temporary(p))
            .collect();
        assert!(temporaries.is_empty(), "SIG{which} left {temporaries:?}");
        assert_no_truncated_file(&dir);
    }
    assert!(cancelled >= 1, "no signal interrupted the campaign");
    let out = bench_command(&dir).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(run_records(&dir), total);
    assert_eq!(
        summary_without_seconds(&dir),
        summary_without_seconds(&reference)
    );
}

/// SIGINT / SIGTERM during `plan` at seeded moments: the run stops between iterations with
/// one error line, and nothing is left — no output folder, no staging folder, no claim file.
#[test]
fn a_signalled_plan_leaves_nothing_behind() {
    let tmp = tempfile::tempdir().unwrap();
    let mut cancelled = 0;
    for round in 0..4 {
        let dir = tmp.path().join(format!("plan{round}"));
        let mut child = Command::new(env!("CARGO_BIN_EXE_firepath"))
            .args(["plan", "--figures", "none", "--iterations", "400", "--out"])
            .arg(&dir)
            .current_dir(tmp.path())
            .env_remove("FIREPATH_DEM")
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let claim = tmp.path().join(format!(".plan{round}.claim"));
        let started = Instant::now();
        while !claim.exists() && child.try_wait().unwrap().is_none() {
            assert!(started.elapsed() < Duration::from_secs(10), "never claimed");
            std::thread::sleep(Duration::from_millis(1));
        }
        std::thread::sleep(delay(200 + round, 300));
        let which = if round % 2 == 0 { "INT" } else { "TERM" };
        let was_running = signal(&mut child, which);
        let out = child.wait_with_output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        let code = out
            .status
            .code()
            .expect("ended by itself, not by the signal");
        let beside: Vec<String> = std::fs::read_dir(tmp.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| n.contains(&format!("plan{round}")))
            .collect();
        if was_running && code == 2 {
            cancelled += 1;
            // Progress lines (stderr off a terminal), then one error line, last.
            let errors: Vec<&str> = stderr.lines().filter(|l| l.starts_with("error")).collect();
            assert_eq!(errors.len(), 1, "{stderr}");
            assert_eq!(stderr.lines().last(), Some(errors[0]), "{stderr}");
            assert!(errors[0].contains("cancelled"), "{stderr}");
            assert!(beside.is_empty(), "SIG{which} left {beside:?}");
        } else {
            assert_eq!(code, 0, "SIG{which}: {stderr}");
            assert_eq!(beside, [format!("plan{round}")]);
        }
    }
    assert!(cancelled >= 1, "no signal interrupted a plan");
}
