//! Regression inputs found with the `scenario` fuzz target (`fuzz/run.sh`) and by hostile DEM
//! paths: every file in `tests/data/fuzz/` must be refused quickly with a clean error whose
//! message contains each line of its `.expect` sibling; a scenario or DEM path that is a
//! device, a folder or a FIFO must give an error, never a hang or an unbounded read.

use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::Duration;

use uav::scenario::{LoadOptions, Scenario};

fn data_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/fuzz")
}

/// Loads `text` on another thread; panics if that panics or takes more than `secs` seconds
/// (the old code panicked, aborted or ran for minutes on some of these inputs).
fn load_within(text: String, base: PathBuf, secs: u64) -> Result<Scenario, String> {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let r = Scenario::from_toml_str_with(&text, &base, &LoadOptions::default());
        let _ = tx.send(r.map_err(|e| e.to_string()));
    });
    match rx.recv_timeout(Duration::from_secs(secs)) {
        Ok(r) => r,
        Err(mpsc::RecvTimeoutError::Timeout) => panic!("loading took more than {secs} s"),
        Err(mpsc::RecvTimeoutError::Disconnected) => panic!("loading panicked"),
    }
}

#[test]
fn stored_fuzz_inputs_are_clean_errors() {
    let empty = tempfile::tempdir().unwrap();
    let mut inputs: Vec<PathBuf> = std::fs::read_dir(data_dir())
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    inputs.sort();
    assert!(!inputs.is_empty(), "no inputs in {}", data_dir().display());
    for input in &inputs {
        let text = std::fs::read_to_string(input).unwrap();
        let expect = std::fs::read_to_string(input.with_extension("expect"))
            .unwrap_or_else(|e| panic!("{}: no .expect file: {e}", input.display()));
        let msg = match load_within(text, empty.path().to_path_buf(), 10) {
            Ok(_) => panic!("{}: accepted; expected an error", input.display()),
            Err(m) => m,
        };
        for want in expect
            .lines()
            .filter(|l| !l.is_empty() && !l.starts_with('#'))
        {
            assert!(
                msg.contains(want),
                "{}: message lacks {want:?}:\n{msg}",
                input.display()
            );
        }
    }
}

fn with_dem(dem: &Path) -> String {
    format!(
        "[terrain]\ndem = {:?}\n[[uav]]\nid = \"a\"\nstart = {{ x = 1, y = 1, agl_m = 150 }}\n\
         goal = {{ x = 5, y = 5, agl_m = 150 }}\n",
        dem.display().to_string()
    )
}

#[test]
fn dem_paths_that_are_not_regular_files_are_errors() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("pipe.asc");
    let made_fifo = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .is_ok_and(|s| s.success());
    let folder = dir.path().join("folder.tif");
    std::fs::create_dir(&folder).unwrap();
    let mut paths = vec![PathBuf::from("/dev/zero"), folder];
    if made_fifo {
        paths.push(fifo);
    } else {
        eprintln!("mkfifo unavailable: FIFO case skipped");
    }
    for p in paths {
        let msg = load_within(with_dem(&p), dir.path().to_path_buf(), 10)
            .expect_err("a non-regular DEM path was accepted");
        assert!(
            msg.contains("<scenario text>: terrain: ")
                && msg.contains(&p.display().to_string())
                && msg.contains("supported: regular files"),
            "{}: {msg}",
            p.display()
        );
    }
}

#[test]
fn scenario_paths_that_are_not_regular_files_are_errors() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("pipe.toml");
    let mut paths = vec![PathBuf::from("/dev/zero"), dir.path().to_path_buf()];
    if std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .is_ok_and(|s| s.success())
    {
        paths.push(fifo);
    }
    for p in paths {
        // /dev/zero was read until memory ran out; opening a FIFO blocked.
        let (tx, rx) = mpsc::channel();
        let q = p.clone();
        std::thread::spawn(move || {
            let r = Scenario::load_with(&q, &LoadOptions::default()).map(|_| ());
            let _ = tx.send(r.map_err(|e| e.to_string()));
        });
        let msg = match rx.recv_timeout(Duration::from_secs(10)) {
            Ok(r) => r.expect_err("a non-regular scenario path was accepted"),
            Err(e) => panic!("{}: loading did not finish: {e:?}", p.display()),
        };
        assert!(
            msg.contains(&p.display().to_string()) && msg.contains("not a regular file"),
            "{}: {msg}",
            p.display()
        );
    }
}
