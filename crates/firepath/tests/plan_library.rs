//! The `planner` library and `firepath plan` write the same files (issue #12 item 1): for every
//! bundled scenario, a small-budget plan run through the library (`PlanRequest` → `resolve` →
//! `run` → `artefacts`) equals, file by file and byte by byte, what the binary writes for the
//! same settings — except the timing fields of run.json and the `opt_ms` column of the
//! report. (The test lives here, not in `crates/planner/tests`, because only this package's
//! tests can run the binary: the planner cannot depend on the crate that depends on it.)

mod common;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use common::{firepath, ok, p};
use serde_json::Value;

/// Every file under `dir`, by relative path.
fn files_under(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    fn walk(root: &Path, dir: &Path, out: &mut BTreeMap<PathBuf, Vec<u8>>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let path = e.unwrap().path();
            if path.is_dir() {
                walk(root, &path, out);
            } else {
                let rel = path.strip_prefix(root).unwrap().to_path_buf();
                out.insert(rel, std::fs::read(&path).unwrap());
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

/// run.json without its wall-clock fields.
fn untimed(v: &mut Value) {
    match v {
        Value::Object(m) => {
            m.remove("created_utc");
            m.remove("timings_s");
            m.remove("optimization_s");
            m.values_mut().for_each(untimed);
        }
        Value::Array(a) => a.iter_mut().for_each(untimed),
        _ => {}
    }
}

/// The report's summary rows end with the run's `opt_ms`.
fn mask_opt_ms(html: &str) -> String {
    let mut out = String::new();
    let mut rest = html;
    while let Some(i) = rest.find("</td></tr>") {
        let cell = rest[..i].rfind("<td>").map_or(i, |j| j + 4);
        out.push_str(&rest[..cell]);
        out.push_str("T</td></tr>");
        rest = &rest[i + "</td></tr>".len()..];
    }
    out.push_str(rest);
    out
}

fn same_files(scenario: &str, dem: Option<&Path>, figures: &str) {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("cli");
    let mut args = vec![
        "plan",
        scenario,
        "--population",
        "10",
        "--evaluations",
        "30",
        "--seed",
        "11",
        "--threads",
        "2",
        "--figures",
        figures,
        "--out",
        p(&out),
    ];
    if let Some(d) = dem {
        args.extend(["--dem", p(d)]);
    }
    ok(firepath(&args));

    let mut request = planner::PlanRequest::new(scenario);
    request.dem = dem.map(Path::to_path_buf);
    request.population = Some(10);
    request.evaluations = Some(30);
    request.seed = Some(11);
    request.threads = Some(2);
    let outcome = request
        .resolve()
        .unwrap()
        .run(&mut planner::NoObserver)
        .unwrap();
    let figures = match figures {
        "svg" => planner::Figures::Svg,
        _ => planner::Figures::None,
    };
    let lib: BTreeMap<PathBuf, Vec<u8>> = outcome
        .artefacts(figures)
        .unwrap()
        .into_iter()
        .map(|a| (a.path, a.bytes))
        .collect();
    let cli = files_under(&out);
    assert_eq!(
        lib.keys().collect::<Vec<_>>(),
        cli.keys().collect::<Vec<_>>(),
        "{scenario}: the same files"
    );
    for (path, bytes) in &lib {
        let theirs = &cli[path];
        let name = path.display().to_string();
        if name == "run.json" {
            let mut a: Value = serde_json::from_slice(bytes).unwrap();
            let mut b: Value = serde_json::from_slice(theirs).unwrap();
            untimed(&mut a);
            untimed(&mut b);
            assert_eq!(a, b, "{scenario}: run.json beyond its timings");
        } else if name == "report.html" {
            assert_eq!(
                mask_opt_ms(&String::from_utf8_lossy(bytes)),
                mask_opt_ms(&String::from_utf8_lossy(theirs)),
                "{scenario}: report.html beyond opt_ms"
            );
        } else {
            assert!(bytes == theirs, "{scenario}: {name} differs");
        }
    }
}

#[test]
fn library_and_cli_write_the_same_files_for_the_synthetic_default() {
    same_files("default", None, "svg");
}

#[test]
fn library_and_cli_write_the_same_files_for_every_bundled_scenario_on_the_dem() {
    let dem = testkit::require_shared!("data/ChrismasTerrain.tif");
    assert!(uav::scenario::bundled::NAMES.len() >= 6);
    for scenario in uav::scenario::bundled::NAMES {
        same_files(scenario, Some(&dem), "none");
    }
}
