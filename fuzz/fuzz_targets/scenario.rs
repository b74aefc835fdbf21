//! Fuzzes `uav::scenario::Scenario::from_toml_str_with` on arbitrary text (invalid UTF-8 is
//! replaced, so every input is a scenario text), with default `LoadOptions` (no `--dem`, no
//! `FIREPATH_DEM`) and an empty base folder, so relative DEM paths never resolve to real
//! files; absolute ones such as `/dev/zero` or a folder must give an error, not a hang.
//!
//! Properties: a validated scenario has rows × cols heights, at least one UAV, each UAV's
//! start and goal inside the map extent and at least one free node, and an altitude band with
//! h_min < h_max; every error message names the scenario (`<scenario text>`).

#![no_main]

use std::path::PathBuf;
use std::sync::OnceLock;

use libfuzzer_sys::fuzz_target;
use uav::scenario::{LoadOptions, Scenario};

const LABEL: &str = "<scenario text>";

fn empty_dir() -> &'static PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let d = std::env::temp_dir().join(format!("firepath-fuzz-empty-{}", std::process::id()));
        std::fs::create_dir_all(&d).expect("create the empty base folder");
        d
    })
}

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let options = LoadOptions::default();
    match Scenario::from_toml_str_with(&text, empty_dir(), &options) {
        Ok(s) => {
            let dem = &s.dem;
            assert_eq!(dem.heights().len(), dem.rows() * dem.cols());
            assert!(!s.uavs.is_empty());
            let ext = dem.extent_m();
            for u in &s.uavs {
                assert!(u.n_nodes >= 1, "{}: {} nodes", u.id, u.n_nodes);
                for p in [u.start.local, u.goal.local] {
                    assert!(
                        p.x_m >= ext.min.x_m
                            && p.x_m <= ext.max.x_m
                            && p.y_m >= ext.min.y_m
                            && p.y_m <= ext.max.y_m,
                        "{}: {p:?} outside {ext:?}",
                        u.id
                    );
                }
            }
            assert!(s.band.h_min_m < s.band.h_max_m, "{:?}", s.band);
            // Ids become file names: each follows the one rule, none collides ignoring case,
            // and every threat that loaded has a positive radius (issue #15).
            for u in &s.uavs {
                assert!(outfile::check_name(&u.id).is_ok(), "id {:?} loaded", u.id);
            }
            let ids: Vec<&str> = s.uavs.iter().map(|u| u.id.as_str()).collect();
            assert_eq!(outfile::case_collision(&ids), None, "{ids:?}");
            assert!(
                s.threats.iter().all(|t| t.radius_m > 0.0),
                "{:?}",
                s.threats
            );
            assert!(s
                .warnings
                .iter()
                .all(|w| w.contains(LABEL) && !w.contains('\n')));
        }
        Err(e) => {
            let msg = e.to_string();
            assert!(
                msg.contains(LABEL),
                "error does not name the scenario: {msg}"
            );
        }
    }
});
