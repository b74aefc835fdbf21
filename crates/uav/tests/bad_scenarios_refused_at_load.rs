//! No scenario of firepath's bad-input suite (`crates/firepath/tests/data/bad/*.toml`) reaches
//! the optimizer (issue #15, class 3): each one is refused by `Scenario::load_with` itself —
//! before any problem is built or any evaluation runs — with a message naming the file and the
//! fragments its `.expect` file requires (the field as written in the file).

use std::path::Path;

use uav::scenario::{LoadOptions, Scenario};

#[test]
fn every_bad_scenario_is_refused_at_load_naming_file_and_field() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../firepath/tests/data/bad");
    let mut paths: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    paths.sort();
    assert!(paths.len() >= 39, "only {} scenario cases", paths.len());
    let mut failures = Vec::new();
    for path in &paths {
        let expect = std::fs::read_to_string(path.with_extension("expect")).unwrap();
        let mut lines = expect.lines();
        let args = lines.next().unwrap();
        assert!(
            args.starts_with("plan {file}"),
            "{}: {args}",
            path.display()
        );
        match Scenario::load_with(path, &LoadOptions::default()) {
            Ok(_) => failures.push(format!("{}: loaded", path.display())),
            Err(e) => {
                let m = e.to_string();
                let name = path.file_name().unwrap().to_str().unwrap();
                for f in std::iter::once(name).chain(lines.filter(|l| !l.is_empty())) {
                    if !m.contains(f) {
                        failures.push(format!("{}: `{f}` missing from {m}", path.display()));
                    }
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
