//! Writes the benchmark point sets to CSV and times firepath's indicators on
//! them, for `benches/moocore_compare.py` (which times moocore on the very
//! same files, in the same run).
//!
//! ```text
//! cargo run --release -p pareto --example indicator_timing -- write DIR
//! cargo run --release -p pareto --example indicator_timing -- time DIR
//! ```
//!
//! `time DIR NAME` times only the case NAME (`hv_m4`, …); `repeat DIR NAME N`
//! computes the hypervolume case NAME N times (for `perf stat` instruction
//! counts).
//! `time` prints one line per measurement: `name<TAB>seconds per call<TAB>value`.
//! Each figure is the median of 5 batches; a batch repeats the call until it
//! has run for at least 0.2 s of wall time, and is measured in CPU time of
//! the calling thread (`/proc/thread-self/schedstat`; wall time elsewhere),
//! as the Python side measures moocore with `time.thread_time`.

use pareto::indicators::{hypervolume, igd};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

#[path = "../benches/support/sets.rs"]
mod sets;

fn write_csv(path: &Path, rows: &[Vec<f64>]) -> std::io::Result<()> {
    // temp file in the same folder, then rename: readers never see half a file
    let tmp = path.with_extension("csv.tmp");
    {
        let mut out = std::io::BufWriter::new(std::fs::File::create(&tmp)?);
        for row in rows {
            let line: Vec<String> = row.iter().map(|x| format!("{x:?}")).collect();
            writeln!(out, "{}", line.join(","))?;
        }
        out.flush()?;
    }
    std::fs::rename(&tmp, path)
}

fn read_csv(path: &Path) -> Result<Vec<Vec<f64>>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    text.lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
        .map(|(n, l)| {
            l.split(',')
                .map(|x| {
                    x.trim()
                        .parse::<f64>()
                        .map_err(|e| format!("{}:{}: {x:?}: {e}", path.display(), n + 1))
                })
                .collect()
        })
        .collect()
}

/// CPU time of the calling thread in seconds (Linux `schedstat`, ns
/// resolution), so that other processes competing for the cores inflate the
/// figures less than wall time; `None` where the file is missing.
fn thread_cpu_seconds() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = text.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

/// Median over 5 batches of the mean time per call (thread CPU time where
/// available, else wall time), and the value.
fn time<F: FnMut() -> f64>(mut f: F) -> (f64, f64) {
    let value = f();
    let clock = thread_cpu_seconds;
    let mut per_call: Vec<f64> = (0..5)
        .map(|_| {
            let start = Instant::now();
            let cpu_start = clock();
            let mut reps = 0u32;
            while reps < 3 || start.elapsed().as_secs_f64() < 0.2 {
                std::hint::black_box(f());
                reps += 1;
            }
            let elapsed = match (cpu_start, clock()) {
                (Some(a), Some(b)) => b - a,
                _ => start.elapsed().as_secs_f64(),
            };
            elapsed / f64::from(reps)
        })
        .collect();
    per_call.sort_by(f64::total_cmp);
    (per_call[2], value)
}

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    let (Some(mode), Some(dir)) = (args.get(1), args.get(2)) else {
        return Err("usage: indicator_timing (write|time) DIR".into());
    };
    let dir = PathBuf::from(dir);
    match mode.as_str() {
        "write" => {
            std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
            let io = |p: PathBuf, rows: &[Vec<f64>]| {
                write_csv(&p, rows).map_err(|e| format!("{}: {e}", p.display()))
            };
            for (name, points, _) in sets::hv_sets() {
                io(dir.join(format!("{name}.csv")), &points)?;
            }
            let (front, reference) = sets::igd_sets();
            io(dir.join("igd_front.csv"), &front)?;
            io(dir.join("igd_reference.csv"), &reference)?;
            Ok(())
        }
        "time" => {
            // an optional third argument times only the named case
            let only = args.get(3).map(String::as_str);
            let wanted = |name: &str| only.is_none_or(|o| o == name);
            for (name, _, r) in sets::hv_sets() {
                if !wanted(&name) {
                    continue;
                }
                let points = read_csv(&dir.join(format!("{name}.csv")))?;
                let (t, v) = time(|| hypervolume(&points, &r));
                println!("{name}\t{t:e}\t{v:?}");
            }
            if !wanted("igd_100_vs_10000") {
                return Ok(());
            }
            let front = read_csv(&dir.join("igd_front.csv"))?;
            let reference = read_csv(&dir.join("igd_reference.csv"))?;
            let (t, v) = time(|| igd(&front, &reference));
            println!("igd_100_vs_10000\t{t:e}\t{v:?}");
            Ok(())
        }
        "repeat" => {
            // fixed work for instruction counts (`perf stat`), which unlike
            // wall time do not depend on what else the machine is running
            let name = args.get(3).ok_or("repeat needs a case name")?;
            let reps: u32 = args
                .get(4)
                .and_then(|n| n.parse().ok())
                .ok_or("repeat needs a repetition count")?;
            let (_, _, r) = sets::hv_sets()
                .into_iter()
                .find(|(n, _, _)| n == name)
                .ok_or_else(|| format!("no hypervolume case {name:?}"))?;
            let points = read_csv(&dir.join(format!("{name}.csv")))?;
            let mut last = 0.0;
            for _ in 0..reps {
                last = std::hint::black_box(hypervolume(&points, &r));
            }
            println!("{name}\t{reps} calls\t{last:?}");
            Ok(())
        }
        other => Err(format!(
            "unknown mode {other:?}, expected write, time or repeat"
        )),
    }
}

fn main() {
    if let Err(e) = run() {
        eprintln!("indicator_timing: {e}");
        std::process::exit(1);
    }
}
