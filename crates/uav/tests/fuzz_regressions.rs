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
    let mut paths = vec![
        (PathBuf::from("/dev/zero"), "is a character device"),
        (folder, "is a folder"),
    ];
    if made_fifo {
        paths.push((fifo, "is a FIFO"));
    } else {
        eprintln!("mkfifo unavailable: FIFO case skipped");
    }
    for (p, kind) in paths {
        let msg = load_within(with_dem(&p), dir.path().to_path_buf(), 10)
            .expect_err("a non-regular DEM path was accepted");
        let want = format!(
            "<scenario text>: terrain file {} (from the scenario's [terrain] dem) {kind}",
            p.display()
        );
        assert!(msg.contains(&want), "{msg}\nlacks {want}");
    }
}

#[test]
fn scenario_paths_that_are_not_regular_files_are_errors() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("pipe.toml");
    let mut paths = vec![
        (PathBuf::from("/dev/zero"), "is a character device"),
        (dir.path().to_path_buf(), "is a folder"),
        (dir.path().join("missing.toml"), "does not exist"),
    ];
    if std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .is_ok_and(|s| s.success())
    {
        paths.push((fifo, "is a FIFO"));
    }
    for (p, kind) in paths {
        // /dev/zero was read until memory ran out; opening a FIFO blocked. `resolve_with` (a
        // bundled name or a path) said "no file at that path" for an existing folder or FIFO.
        let (tx, rx) = mpsc::channel();
        let q = p.clone();
        std::thread::spawn(move || {
            let r = Scenario::load_with(&q, &LoadOptions::default()).map(|_| ());
            let s = Scenario::resolve_with(q.to_str().unwrap(), &LoadOptions::default());
            let _ = tx.send((
                r.map_err(|e| e.to_string()),
                s.map(|_| ()).map_err(|e| e.to_string()),
            ));
        });
        let (msg, resolved) = match rx.recv_timeout(Duration::from_secs(10)) {
            Ok((r, s)) => (
                r.expect_err("a non-regular scenario path was accepted"),
                s.expect_err("a non-regular scenario path was resolved"),
            ),
            Err(e) => panic!("{}: loading did not finish: {e:?}", p.display()),
        };
        let want = format!(
            "{} (from the scenario argument) {kind}; expected a scenario TOML file",
            p.display()
        );
        assert!(msg.contains(&want), "{msg}\nlacks {want}");
        if kind != "does not exist" {
            assert!(resolved.contains(&want), "{resolved}\nlacks {want}");
        } else {
            assert!(resolved.contains("not a bundled scenario"), "{resolved}");
        }
    }
}

/// A DEM path that exists but is not a regular file is named exactly, with where it came from.
#[test]
fn dem_paths_say_what_they_are_and_where_they_came_from() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = |dem: &str| {
        format!(
            "[terrain]\ndem = \"{dem}\"\n[[uav]]\nid = \"a\"\nstart = {{ x = 1.0, y = 1.0, agl_m = 100.0 }}\ngoal = {{ x = 2.0, y = 2.0, agl_m = 100.0 }}\n"
        )
    };
    let folder = dir.path().join("tiles.tif");
    std::fs::create_dir(&folder).unwrap();
    let text = scenario(folder.to_str().unwrap());
    let m = Scenario::from_toml_str_with(&text, dir.path(), &LoadOptions::default())
        .unwrap_err()
        .to_string();
    let want = format!(
        "terrain file {} (from the scenario's [terrain] dem) is a folder; expected a GeoTIFF",
        folder.display()
    );
    assert!(m.contains(&want), "{m}");
    let env = LoadOptions {
        env_dem: Some(PathBuf::from("/dev/null")),
        ..LoadOptions::default()
    };
    let m = Scenario::from_toml_str_with(&text, dir.path(), &env)
        .unwrap_err()
        .to_string();
    assert!(
        m.contains("/dev/null (from FIREPATH_DEM) is a character device"),
        "{m}"
    );
    let flag = LoadOptions::default().with_dem(dir.path());
    let m = Scenario::from_toml_str_with(&text, dir.path(), &flag)
        .unwrap_err()
        .to_string();
    assert!(m.contains("(from --dem) is a folder"), "{m}");
    let missing = scenario("nowhere.tif");
    let m = Scenario::from_toml_str_with(&missing, dir.path(), &LoadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        m.contains("nowhere.tif (from the scenario's [terrain] dem)"),
        "{m}"
    );
}
