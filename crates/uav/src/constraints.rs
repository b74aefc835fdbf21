//! Constraint groups of the path problems and their breakdown (spec `uav-model.md` §4, §5, §6).
//!
//! The engine sees one non-negative, dimensionless amount per named group; their sum is the
//! violation `L` of constrained domination (`L = 0` ⇔ feasible), and the number of positive
//! groups is the `k_i` of PVDE-MOJS's initial elimination. The breakdown also keeps the raw
//! amounts in metres / radians (frame units for the parity model).
//!
//! | group | raw amount | dimensionless amount |
//! |---|---|---|
//! | `threat` | Σ (R + D − d) over colliding pairs (m) | Σ (R + D − d)/(R + D) |
//! | `clearance` | Σ deficits below `min_clearance_m` along segments (m) | raw / `min_clearance_m` |
//! | `turn` | Σ max(0, θ_j − θ_max) (rad) | raw / θ_max |
//! | `climb` | Σ max(0, \|γ_j\| − γ_max) (rad) | raw / γ_max |
//! | `wind` | Σ max(0, \|Δφ_k\| − Δφ_max) (rad) | raw / Δφ_max |
//! | `void` | horizontal length over DEM void cells (m; revision 2, voids left no-fly) | raw / cell size |
//! | `separation` | Σ over earlier UAVs max(0, `separation_m` − closest approach) (m) | raw / `separation_m` |
//!
//! The SPSO parity model has the single group `threat` with the raw amount `Σ (R + D − d)` in
//! cells (spec §5, not normalized), plus `separation` (raw, frame units) when earlier paths
//! exist.

/// Group name of threat collisions.
pub const THREAT: &str = "threat";
/// Group name of terrain clearance.
pub const CLEARANCE: &str = "clearance";
/// Group name of turning-angle limits.
pub const TURN: &str = "turn";
/// Group name of climb-angle limits.
pub const CLIMB: &str = "climb";
/// Group name of wind heading-deviation limits.
pub const WIND: &str = "wind";
/// Group name of flight over DEM voids (revision 2 with `nodata = "no-fly"` voids, §3a).
pub const VOID: &str = "void";
/// Group name of separation from earlier UAVs.
pub const SEPARATION: &str = "separation";

/// The group names of a firepath problem: the five model groups, `void` when the DEM has
/// no-fly voids (revision 2 only), `separation` last and only with earlier paths.
pub fn firepath_groups(with_void: bool, with_separation: bool) -> Vec<String> {
    let mut v: Vec<String> = [THREAT, CLEARANCE, TURN, CLIMB, WIND]
        .iter()
        .map(|s| s.to_string())
        .collect();
    if with_void {
        v.push(VOID.to_string());
    }
    if with_separation {
        v.push(SEPARATION.to_string());
    }
    v
}

/// The group names of an SPSO-parity problem.
pub fn parity_groups(with_separation: bool) -> Vec<String> {
    let mut v = vec![THREAT.to_string()];
    if with_separation {
        v.push(SEPARATION.to_string());
    }
    v
}

/// One group of a detailed evaluation.
#[derive(Debug, Clone, PartialEq)]
pub struct GroupAmount {
    /// Group name.
    pub name: String,
    /// Raw amount (metres or radians; frame units in the parity model).
    pub raw: f64,
    /// What the engine sums into the violation (dimensionless, or raw in the parity model).
    pub amount: f64,
}

/// Per-group amounts of one path, in the order of the problem's `constraint_names()`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ConstraintBreakdown {
    /// One entry per declared group.
    pub groups: Vec<GroupAmount>,
}

impl ConstraintBreakdown {
    /// Total violation `L = Σ amount`.
    pub fn violation(&self) -> f64 {
        self.groups.iter().map(|g| g.amount).sum()
    }
    /// Number of violated groups `k_i`.
    pub fn violated_groups(&self) -> usize {
        self.groups.iter().filter(|g| g.amount > 0.0).count()
    }
    /// The group called `name`, if declared.
    pub fn get(&self, name: &str) -> Option<&GroupAmount> {
        self.groups.iter().find(|g| g.name == name)
    }
}

/// `raw / scale`, with a zero scale meaning "any positive raw amount is one unit" so the
/// amount stays finite.
#[inline]
pub(crate) fn normalize(raw: f64, scale: f64) -> f64 {
    if scale > 0.0 {
        raw / scale
    } else if raw > 0.0 {
        1.0
    } else {
        0.0
    }
}
