//! SPSO parity cost model (spec `uav-model.md` §5): SPSO's `MyCost.m` (Phung & Ha 2021,
//! Eqs. (1)–(7) of their paper, reused by the 2025 paper §2) reproduced bit for bit, following
//! the behaviour documented in `oracles/spso/README.md` (no SPSO code is copied).
//!
//! Frame: x = column, y = row, 1-based, row 1 north, one unit per cell; z in metres.
//! - heights `H(round(y), round(x))`, `round` half away from zero ([`f64::round`]);
//! - `z_abs = f32(z_rel) + H` formed in single precision, then widened;
//! - J1 = Σ 3-D segment lengths over all n + 1 segments;
//! - J2 = Σ over threats (outer) and segments (inner): 0 if d > R + D + S, ∞ if d < R + D,
//!   else R + D + S − d (D = 1, S = 10);
//! - J3 = Σ over free nodes |z_rel − (z_min + z_max)/2|;
//! - J4 (degrees) = Σ over free nodes: the whole turning angle if > 45°, plus the whole
//!   climb-angle change if > 45°; zero projections borrow the nearest earlier (incoming) / later
//!   (outgoing) non-zero projection, climb angles use the borrowed projection's length with the
//!   node's own Δz_abs; atan2(0, 0) = 0;
//! - cost = 5·J1 + J2 + 10·J3 + J4 (∞ on collision).
//!
//! As an engine problem: objectives (J1, J2_fin, J3, J4) with J2_fin counting a collision as S,
//! violation L = Σ (R + D − d) over colliding pairs (cells), scalar cost
//! 5·J1 + J2_fin + 10·J3 + J4.

use crate::config::PlanPoint;
use crate::threat::point_segment_distance;

/// SPSO's drone size D (cells), a constant in `MyCost.m`.
pub const DRONE_SIZE: f64 = 1.0;
/// SPSO's danger distance S (cells), a constant in `MyCost.m`.
pub const DANGER_DIST: f64 = 10.0;
/// SPSO's J4 thresholds (degrees).
pub const TURN_MAX_DEG: f64 = 45.0;
/// SPSO's J4 climb-change threshold (degrees).
pub const CLIMB_MAX_DEG: f64 = 45.0;
/// (tan 22°)²: two climb angles whose slopes are both below tan 22° differ by less than 44°.
const GENTLE_SLOPE_SQ: f64 = 0.404 * 0.404;
/// Weights b1..b4 of SPSO's cost.
pub const WEIGHTS: [f64; 4] = [5.0, 1.0, 10.0, 1.0];

/// SPSO's terms of one path.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SpsoTerms {
    /// J1, path length (cells / metres mixed as SPSO does).
    pub j1: f64,
    /// J2, threat cost; +∞ on collision.
    pub j2: f64,
    /// J2 with each colliding pair counted as S (finite).
    pub j2_fin: f64,
    /// J3, altitude cost (metres).
    pub j3: f64,
    /// J4, smoothness cost (degrees).
    pub j4: f64,
    /// Σ (R + D − d) over colliding pairs (cells): the parity violation L.
    pub violation: f64,
    /// SPSO's cost 5·J1 + J2 + 10·J3 + J4; +∞ on collision.
    pub cost: f64,
    /// 5·J1 + J2_fin + 10·J3 + J4 (finite).
    pub scalar_cost: f64,
}

impl SpsoTerms {
    /// SPSO's value for reports: the cost, or `"inf"` on collision.
    pub fn cost_display(&self) -> String {
        if self.cost.is_finite() {
            format!("{}", self.cost)
        } else {
            "inf".to_string()
        }
    }
}

/// `atan2d` as Octave computes it: `180 ./ pi .* atan2 (y, x)`.
#[inline]
fn atan2d(y: f64, x: f64) -> f64 {
    180.0 / std::f64::consts::PI * y.atan2(x)
}

/// `v.round() as usize` (half away from zero, as Octave's `round`) without the libm call that
/// `f64::round` is on baseline x86-64: for 0 ≤ v < 2^52 the fraction `v − ⌊v⌋` is exact, so
/// rounding up exactly when it is ≥ 0.5 gives the same integer; other values take `round`.
#[inline]
fn round_half_away(v: f64) -> usize {
    if (0.0..4_503_599_627_370_496.0).contains(&v) {
        let t = v as usize;
        t + usize::from(v - t as f64 >= 0.5)
    } else {
        v.round() as usize
    }
}

/// The raster and threats the parity cost reads.
#[derive(Debug)]
pub(crate) struct ParityModel<'a> {
    /// Row-major f32 heights, row 0 north.
    pub heights: &'a [f32],
    pub cols: usize,
    /// `[x, y, R]` per threat (cells).
    pub threats: &'a [(f64, f64, f64)],
    pub band_mid_m: f64,
}

/// Reusable buffers (no allocation once sized).
#[derive(Debug, Default, Clone)]
pub(crate) struct ParityScratch {
    /// x, y, z_abs of the n + 2 points.
    pub pts: Vec<[f64; 3]>,
    /// Squared horizontal projection length of each segment (the root is taken only when a
    /// climb angle is needed).
    pub h2: Vec<f64>,
    /// Δz_abs of each segment (m).
    pub dz: Vec<f64>,
    /// Bounding box `[x_min, x_max, y_min, y_max]` of each segment, shared by all threats'
    /// box pre-tests.
    pub bbox: Vec<[f64; 4]>,
}

impl ParityModel<'_> {
    /// `H(round(y), round(x))` for a point already clamped to the raster.
    #[inline]
    pub(crate) fn height(&self, x: f64, y: f64) -> f32 {
        let col = round_half_away(x) - 1;
        let row = round_half_away(y) - 1;
        self.heights[row * self.cols + col]
    }

    /// `z_abs` of a point, formed in single precision.
    #[inline]
    pub(crate) fn z_abs(&self, p: &PlanPoint) -> f64 {
        f64::from(p.agl_m as f32 + self.height(p.x, p.y))
    }

    /// SPSO's terms of `start, nodes, goal`.
    pub(crate) fn evaluate(
        &self,
        start: PlanPoint,
        nodes: &[PlanPoint],
        goal: PlanPoint,
        s: &mut ParityScratch,
    ) -> SpsoTerms {
        let n = nodes.len();
        s.pts.clear();
        for p in std::iter::once(&start)
            .chain(nodes)
            .chain(std::iter::once(&goal))
        {
            s.pts.push([p.x, p.y, self.z_abs(p)]);
        }
        let pts = &s.pts;
        let n_seg = n + 1;
        let mut t = SpsoTerms::default();
        // J1 and per-segment projections / own climb angles.
        s.h2.clear();
        s.dz.clear();
        s.bbox.clear();
        for k in 0..n_seg {
            let (a, b) = (pts[k], pts[k + 1]);
            let (dx, dy, dz) = (b[0] - a[0], b[1] - a[1], b[2] - a[2]);
            t.j1 += (dx * dx + dy * dy + dz * dz).sqrt();
            s.h2.push(dx * dx + dy * dy);
            s.dz.push(dz);
            s.bbox.push([
                a[0].min(b[0]),
                a[0].max(b[0]),
                a[1].min(b[1]),
                a[1].max(b[1]),
            ]);
        }
        // J2: threats outer, segments inner, as MyCost.m sums them.
        let mut j2_inf = false;
        for &(cx, cy, r) in self.threats {
            let far = r + DRONE_SIZE + DANGER_DIST;
            let near = r + DRONE_SIZE;
            for (k, bb) in s.bbox.iter().enumerate() {
                // The box test (`threat::beyond_reach` on the precomputed box) only skips pairs
                // that are certainly farther than R + D + S.
                if cx + far < bb[0] || cx - far > bb[1] || cy + far < bb[2] || cy - far > bb[3] {
                    continue;
                }
                let (a, b) = (pts[k], pts[k + 1]);
                let d = point_segment_distance(cx, cy, a[0], a[1], b[0], b[1]);
                if d > far {
                } else if d < near {
                    j2_inf = true;
                    t.j2_fin += DANGER_DIST;
                    t.violation += near - d;
                } else {
                    let c = far - d;
                    t.j2 += c;
                    t.j2_fin += c;
                }
            }
        }
        if j2_inf {
            t.j2 = f64::INFINITY;
        }
        for p in nodes {
            t.j3 += (p.agl_m - self.band_mid_m).abs();
        }
        // J4 over the free nodes (point index i = 1..=n).
        let nonzero = |k: usize| pts[k + 1][0] != pts[k][0] || pts[k + 1][1] != pts[k][1];
        for i in 1..=n {
            let k1 = (0..i).rev().find(|&k| nonzero(k)).unwrap_or(0);
            let k2 = (i..n_seg).find(|&k| nonzero(k)).unwrap_or(n_seg - 1);
            let s1 = [pts[k1 + 1][0] - pts[k1][0], pts[k1 + 1][1] - pts[k1][1]];
            let s2 = [pts[k2 + 1][0] - pts[k2][0], pts[k2 + 1][1] - pts[k2][1]];
            let cross = (s1[0] * s2[1] - s1[1] * s2[0]).abs();
            let dot = s1[0] * s2[0] + s1[1] * s2[1];
            // atan2(|c|, d) > 45° needs |c| ≳ d; skip the atan2 when it clearly is not.
            if cross >= dot * (1.0 - 1e-9) {
                let turn = atan2d(cross, dot);
                if turn.abs() > TURN_MAX_DEG {
                    t.j4 += turn.abs();
                }
            }
            // Climb angles: own Δz_abs, borrowed projection length. Two slopes of at most
            // tan 22° cannot differ by more than 45°, so their atan2 is skipped.
            let (dz1, h1_sq) = (s.dz[i - 1], s.h2[k1]);
            let (dz2, h2_sq) = (s.dz[i], s.h2[k2]);
            if dz1 * dz1 > GENTLE_SLOPE_SQ * h1_sq || dz2 * dz2 > GENTLE_SLOPE_SQ * h2_sq {
                let change = (atan2d(dz2, h2_sq.sqrt()) - atan2d(dz1, h1_sq.sqrt())).abs();
                if change > CLIMB_MAX_DEG {
                    t.j4 += change;
                }
            }
        }
        let [b1, b2, b3, b4] = WEIGHTS;
        t.cost = b1 * t.j1 + b2 * t.j2 + b3 * t.j3 + b4 * t.j4;
        t.scalar_cost = b1 * t.j1 + b2 * t.j2_fin + b3 * t.j3 + b4 * t.j4;
        t
    }
}

#[cfg(test)]
mod tests {
    use super::round_half_away;

    #[test]
    fn rounding_matches_f64_round() {
        let mut v = vec![
            0.0,
            0.49999999999999994,
            0.5,
            1.0,
            1.5,
            2.5,
            1044.5,
            1044.4999999999998,
            1045.0,
            878.500_000_000_000_1,
            4_503_599_627_370_495.5,
            4_503_599_627_370_496.0,
            9.1e15,
        ];
        for k in 0..20_000 {
            let x = f64::from(k) * 0.0527 + 1.0;
            v.extend([
                x,
                x.floor() + 0.5,
                f64::from_bits((x.floor() + 0.5).to_bits() - 1),
            ]);
        }
        for x in v {
            assert_eq!(round_half_away(x), x.round() as usize, "{x}");
        }
    }
}
