//! The **paper model**'s objectives F1–F5 and the raw amounts of its constraint groups
//! (`cost_model = "paper"`, revision 1 of the firepath model, frozen: spec `uav-model.md` §3–§4; paper §2.1–§2.3: F1 length Eq. (1), F2 threat Eq. (2), F3
//! altitude and F4 smoothness of §2.2 (the paper's text cites them as Eqs. (8) and (4)), F5 wind
//! heading deviation Eq. (9); the constraints are the `s.t.` part of the paper's §2.4).
//!
//! Input: the decoded path (start, n free nodes, goal) with ground heights, so every point has
//! an absolute altitude `z = AGL + h(x, y)`; segments `s_j = [P_j, P_{j+1}]`, j = 0..n.
//! - F1 = Σ 3-D segment lengths (m);
//! - F2 = Σ over (segment, threat): 0 / `R + D + S − d` / `S` on collision (m);
//! - F3 = Σ_{free nodes} |AGL − (h_min + h_max)/2| (m);
//! - F4 = a1 Σ θ_j + a2 Σ |γ_j − γ_{j−1}| over the n interior vertices (rad); θ from horizontal
//!   projections, a zero projection borrowing its nearest non-zero neighbour (as SPSO);
//!   γ = atan2(Δz, horizontal length), ±π/2 for a vertical segment (no borrowing);
//! - F5 = Σ |Δφ| over segments (rad), see [`crate::wind`].
//!
//! Raw constraint amounts (metres / radians): threat Σ(R + D − d), clearance Σ deficits,
//! turn Σ max(0, θ − θ_max), climb Σ max(0, |γ| − γ_max), wind Σ max(0, |Δφ| − Δφ_max).
//! Their dimensionless forms are made in [`crate::constraints`].

use crate::config::{PlanPoint, UavParams};
use crate::threat::{beyond_reach, classify, point_segment_distance, ThreatContact};
use crate::wind::{heading_deviation_rad, WindMap};
use terrain::clearance::{MaxPyramid, Point3, SegmentClearance};
use terrain::Dem;

/// How the clearance group samples the terrain (spec §4 "clearance").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ClearanceMethod {
    /// Max-height pyramid: skip blocks that are certainly clear, sample the rest (default).
    #[default]
    Pyramid,
    /// Every sample, at most one cell apart (the reference; slower).
    Naive,
}

/// Per-segment results of a firepath evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SegmentData {
    /// Horizontal length (m).
    pub horizontal_m: f64,
    /// 3-D length with absolute altitudes (m).
    pub length_m: f64,
    /// Climb angle γ = atan2(Δz, horizontal) (rad).
    pub climb_rad: f64,
    /// Wind heading deviation Δφ (rad, in (−π, π]).
    pub wind_deviation_rad: f64,
    /// This segment's F2 contribution, all threats (m).
    pub threat_cost_m: f64,
    /// Σ collision depths R + D − d over threats (m).
    pub collision_depth_m: f64,
    /// Σ clearance deficits over the segment's samples (m).
    pub clearance_deficit_m: f64,
    /// Lowest AGL along the segment (m); with the pyramid method only a lower bound when it is
    /// above the required clearance.
    pub min_agl_m: f64,
}

/// The parts of a metric model (paper, revision 2) the evaluators need, borrowed from the
/// problem: [`ModelParts::evaluate_paper`] here, `evaluate_flown` in [`crate::flown_path`].
#[derive(Debug)]
pub(crate) struct ModelParts<'a> {
    pub dem: &'a Dem,
    pub pyramid: Option<&'a MaxPyramid>,
    pub clearance: ClearanceMethod,
    pub threats: &'a [(f64, f64, f64)],
    pub wind: &'a WindMap,
    pub uav: &'a UavParams,
    pub band_mid_m: f64,
    pub turn_a1: f64,
    pub climb_a2: f64,
}

/// Reusable buffers of one evaluation (no allocation once sized).
#[derive(Debug, Default, Clone)]
pub(crate) struct FirepathScratch {
    /// x, y, absolute z of the n + 2 points (m).
    pub pts: Vec<[f64; 3]>,
    /// AGL of the n + 2 points (m).
    pub agl: Vec<f64>,
    /// Ground height of the n + 2 points (m).
    pub ground: Vec<f64>,
    /// n + 1 segments.
    pub seg: Vec<SegmentData>,
    /// Turning angle θ_j at the n free nodes (rad).
    pub turn: Vec<f64>,
}

/// Objectives and raw amounts of one evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct FirepathTotals {
    pub f: [f64; 5],
    pub threat_raw_m: f64,
    pub threat_norm: f64,
    pub clearance_raw_m: f64,
    pub turn_raw_rad: f64,
    pub climb_raw_rad: f64,
    pub wind_raw_rad: f64,
}

/// Ground height at a model-frame point. NoData is rejected when the problem is built and the
/// point is finite and on the map, so the error branch is unreachable; should it ever happen the
/// DEM maximum is used, which errs towards reporting a clearance violation, never a silent 0.
#[inline]
pub(crate) fn ground_m(dem: &Dem, x_m: f64, y_m: f64, fallback_m: f64) -> f64 {
    // The DEM's own bilinear sampler, bit for bit, without its libm `floor` calls.
    terrain::clearance::sample_bilinear_fast(dem, terrain::LocalPoint::new(x_m, y_m))
        .unwrap_or(fallback_m)
}

impl ModelParts<'_> {
    /// The paper model: fills `s` from the path `start, nodes, goal` and returns the totals.
    pub(crate) fn evaluate_paper(
        &self,
        start: PlanPoint,
        nodes: &[PlanPoint],
        goal: PlanPoint,
        dem_max_m: f64,
        s: &mut FirepathScratch,
    ) -> FirepathTotals {
        let n = nodes.len();
        s.pts.clear();
        s.agl.clear();
        s.ground.clear();
        for p in std::iter::once(&start)
            .chain(nodes)
            .chain(std::iter::once(&goal))
        {
            let h = ground_m(self.dem, p.x, p.y, dem_max_m);
            s.pts.push([p.x, p.y, p.agl_m + h]);
            s.agl.push(p.agl_m);
            s.ground.push(h);
        }
        let mut t = FirepathTotals::default();
        let u = self.uav;
        s.seg.clear();
        for k in 0..=n {
            let (a, b) = (s.pts[k], s.pts[k + 1]);
            let (dx, dy, dz) = (b[0] - a[0], b[1] - a[1], b[2] - a[2]);
            let horizontal_m = (dx * dx + dy * dy).sqrt();
            let length_m = (dx * dx + dy * dy + dz * dz).sqrt();
            let climb_rad = dz.atan2(horizontal_m);
            let wind_deviation_rad = if self.wind.is_calm() {
                0.0
            } else {
                let w = self.wind.at((a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0);
                heading_deviation_rad(dx, dy, w, u.airspeed_mps)
            };
            let mut threat_cost_m = 0.0;
            let mut collision_depth_m = 0.0;
            for &(cx, cy, r) in self.threats {
                if beyond_reach(
                    cx,
                    cy,
                    a[0],
                    a[1],
                    b[0],
                    b[1],
                    r + u.diameter_m + u.safety_distance_m,
                ) {
                    continue;
                }
                let d = point_segment_distance(cx, cy, a[0], a[1], b[0], b[1]);
                match classify(d, r, u.diameter_m, u.safety_distance_m) {
                    ThreatContact::Clear => {}
                    ThreatContact::Danger(c) => threat_cost_m += c,
                    ThreatContact::Collision(depth) => {
                        threat_cost_m += u.safety_distance_m;
                        collision_depth_m += depth;
                        t.threat_norm += depth / (r + u.diameter_m);
                    }
                }
            }
            let c = self.segment_clearance(a, b);
            t.f[0] += length_m;
            t.f[1] += threat_cost_m;
            t.f[4] += wind_deviation_rad.abs();
            t.threat_raw_m += collision_depth_m;
            t.clearance_raw_m += c.deficit_sum_m;
            t.climb_raw_rad += (climb_rad.abs() - u.max_climb_rad).max(0.0);
            t.wind_raw_rad += (wind_deviation_rad.abs() - u.max_wind_deviation_rad).max(0.0);
            s.seg.push(SegmentData {
                horizontal_m,
                length_m,
                climb_rad,
                wind_deviation_rad,
                threat_cost_m,
                collision_depth_m,
                clearance_deficit_m: c.deficit_sum_m,
                min_agl_m: c.min_agl_m,
            });
        }
        for j in 1..=n {
            t.f[2] += (s.agl[j] - self.band_mid_m).abs();
        }
        // Turning angles with SPSO's borrowing of the nearest non-zero projection.
        s.turn.clear();
        let mut turn_sum = 0.0;
        let mut climb_change_sum = 0.0;
        for j in 1..=n {
            let s1 = (0..j)
                .rev()
                .map(|k| horizontal(&s.pts, k))
                .find(|v| v[0] != 0.0 || v[1] != 0.0)
                .unwrap_or([0.0, 0.0]);
            let s2 = (j..=n)
                .map(|k| horizontal(&s.pts, k))
                .find(|v| v[0] != 0.0 || v[1] != 0.0)
                .unwrap_or([0.0, 0.0]);
            let cross = s1[0] * s2[1] - s1[1] * s2[0];
            let dot = s1[0] * s2[0] + s1[1] * s2[1];
            let theta = cross.abs().atan2(dot);
            s.turn.push(theta);
            turn_sum += theta;
            climb_change_sum += (s.seg[j].climb_rad - s.seg[j - 1].climb_rad).abs();
            t.turn_raw_rad += (theta - u.max_turn_rad).max(0.0);
        }
        t.f[3] = self.turn_a1 * turn_sum + self.climb_a2 * climb_change_sum;
        t
    }

    #[inline]
    fn segment_clearance(&self, a: [f64; 3], b: [f64; 3]) -> SegmentClearance {
        let pa = Point3::new(a[0], a[1], a[2]);
        let pb = Point3::new(b[0], b[1], b[2]);
        let req = self.uav.min_clearance_m;
        let r = match (self.clearance, self.pyramid) {
            (ClearanceMethod::Pyramid, Some(p)) => p.segment_clearance(self.dem, pa, pb, req),
            _ => terrain::clearance::segment_clearance_naive(self.dem, pa, pb, req),
        };
        // Unreachable after validation (finite points, no NoData); a failure counts as one full
        // clearance deficit so it can never pass as feasible.
        r.unwrap_or(SegmentClearance {
            min_agl_m: 0.0,
            min_agl_exact: false,
            deficit_sum_m: req,
            samples: 0,
            evaluated: 0,
        })
    }
}

#[inline]
fn horizontal(pts: &[[f64; 3]], k: usize) -> [f64; 2] {
    [pts[k + 1][0] - pts[k][0], pts[k + 1][1] - pts[k][1]]
}
