//! The scenarios shipped inside the binary (spec `uav-model.md` §8), embedded from
//! `crates/uav/scenarios/*.toml` with `include_str!` so `firepath` runs them with no file.
//!
//! | name | terrain | what |
//! |---|---|---|
//! | `default` | synthetic, 1 km², Kinglake National Park (Victoria, Australia) | paper's threats ×0.95, two UAVs, 2×2 wind |
//! | `paper-run-1..3` | `ChrismasTerrain.tif`, `cell_size_m = 1`, no geography | Table 3 runs, Table 1 threats |
//! | `christmas-island` | `ChrismasTerrain.tif`, true 5 m cells, georeferenced | the same layout ×5 |
//! | `spso` | `ChrismasTerrain.tif` | SPSO's scenario, parity cost model |
//! | `fire-line-gap` | synthetic, 1.5 km² | issue #14's hard case: a fire line across the map with one 360 m gap off the direct line |
//! | `many-threats` | synthetic, 1.2 km² | issue #14's hard case: 25 burning cells on the diagonal, 16 nodes, ~40 m corridors |
//! | `valley-corridor` | synthetic, 2.25 km², a valley | issue #14's hard case: the only passage is a 632 m corridor between two burning slopes, 20 nodes |
//!
//! The DEM-based ones name `ChrismasTerrain.tif` relative to the scenario file; bundled, they
//! find it through `--dem PATH`, `FIREPATH_DEM`, or in the current folder.

/// Bundled scenario names, in the order `firepath` lists them.
pub const NAMES: [&str; 9] = [
    "default",
    "paper-run-1",
    "paper-run-2",
    "paper-run-3",
    "christmas-island",
    "spso",
    "fire-line-gap",
    "many-threats",
    "valley-corridor",
];

const TEXTS: [&str; 9] = [
    include_str!("../../scenarios/default.toml"),
    include_str!("../../scenarios/paper-run-1.toml"),
    include_str!("../../scenarios/paper-run-2.toml"),
    include_str!("../../scenarios/paper-run-3.toml"),
    include_str!("../../scenarios/christmas-island.toml"),
    include_str!("../../scenarios/spso.toml"),
    include_str!("../../scenarios/fire-line-gap.toml"),
    include_str!("../../scenarios/many-threats.toml"),
    include_str!("../../scenarios/valley-corridor.toml"),
];

/// The (static name, TOML text) of a bundled scenario; `None` for an unknown name.
///
/// ```
/// let (name, text) = uav::scenario::bundled::get("spso").unwrap();
/// assert_eq!(name, "spso");
/// assert!(text.contains("spso-parity"));
/// assert!(uav::scenario::bundled::get("nope").is_none());
/// ```
pub fn get(name: &str) -> Option<(&'static str, &'static str)> {
    NAMES
        .iter()
        .zip(TEXTS)
        .find(|(n, _)| **n == name)
        .map(|(n, t)| (*n, t))
}

/// The bundled name closest to `name` (case ignored; edit distance at most a third of the
/// longer name, at least 2), if any: `cristmas-island` → `christmas-island`, `Default` →
/// `default`.
///
/// ```
/// use uav::scenario::bundled::suggestion;
/// assert_eq!(suggestion("cristmas-island"), Some("christmas-island"));
/// assert_eq!(suggestion("Default"), Some("default"));
/// assert_eq!(suggestion("PAPER-RUN-2"), Some("paper-run-2"));
/// assert_eq!(suggestion("my-mission.toml"), None);
/// ```
pub fn suggestion(name: &str) -> Option<&'static str> {
    let wanted = name.trim().to_lowercase();
    if wanted.is_empty() {
        return None;
    }
    let (best, distance) = NAMES
        .iter()
        .map(|n| (*n, moo::algorithms::registry::edit_distance(&wanted, n)))
        .min_by_key(|&(_, d)| d)?;
    let longer = wanted.chars().count().max(best.len());
    (distance <= (longer / 3).max(2)).then_some(best)
}

/// ` (did you mean `NAME`?)` for [`suggestion`], else empty.
pub fn did_you_mean(name: &str) -> String {
    suggestion(name)
        .map(|s| format!(" (did you mean `{s}`?)"))
        .unwrap_or_default()
}

/// True when the bundled scenario's terrain is a DEM file (it needs `--dem`/`FIREPATH_DEM`).
pub fn needs_dem_file(name: &str) -> bool {
    get(name).is_some_and(|(_, t)| t.contains("\ndem = "))
}
