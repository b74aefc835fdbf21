//! The firepath model, **revision 2** (`cost_model = "firepath"`; spec `uav-model.md` §3a):
//! every objective and constraint amount is a function of the **flown 3-D polyline**, so
//! inserting a node on a segment's own line or duplicating a node changes nothing (to rounding).
//! The paper's node-summed formulas (§3, [`crate::objectives`]) rewarded stacking nodes: with
//! every step length 0 the path collapsed to one straight segment that scored better than the
//! same line flown with evenly spaced nodes.
//!
//! Steps (spec §3a "Definitions"): absolute altitude `z = AGL + h(x, y)` at the decoded nodes,
//! straight segments in absolute altitude between them; **simplify** by merging consecutive
//! points closer than 1 mm (3-D; the start and the goal always stay); then, with `L` the 3-D
//! length and `agl(s)` the true height above the bilinear ground along the path:
//! - F1 = `L` (m);
//! - F2 = `Σ_threats max(0, R + D + S − d_min)` with `d_min` the planar distance from the
//!   threat's centre to the whole path (m);
//! - F3 = mean of `|agl(s_i) − (h_min + h_max)/2|` at `K = 128` points `s_i = (i + ½)·L/K` of
//!   the whole path (m);
//! - F4 = `a1 Σ θ_j + a2 Σ |γ_j − γ_{j−1}|`: turns between consecutive non-vertical segments (a
//!   run of vertical ones skipped, its turn counted once), climb changes between consecutive
//!   segments (γ = ±π/2 for vertical ones) (rad);
//! - F5 = horizontal-length-weighted mean of `|Δφ|` over the pieces of the segments cut at the
//!   wind-grid lines, each piece with its own region's wind (rad; 0 without horizontal length).
//!
//! Constraint amounts (dimensionless): threat `Σ max(0, R + D − d_min)/(R + D)`; clearance
//! `max(0, c − min agl)/c` with the **exact** minimum ([`terrain::exact_clearance`]); turn
//! `Σ max(0, θ_j − θ_max)/θ_max`; climb `Σ (ℓ_k/L)·max(0, |γ_k| − γ_max)/γ_max`; wind
//! `Σ (ℓ_p^h/L^h)·max(0, |Δφ_p| − Δφ_max)/Δφ_max`. Raw amounts keep metres / radians: threat
//! `Σ max(0, R + D − d_min)`, clearance `max(0, c − min agl)`, turn `Σ max(0, θ − θ_max)`,
//! climb and wind the same weighted sums before the division by the limit. Over a DEM whose
//! voids stay no-fly (spec §1 `nodata`), the `void` group is the horizontal length over void
//! cells divided by the cell size; the clearance walk leaves cells with a void corner out.

use crate::config::PlanPoint;
use crate::constraints::normalize;
use crate::objectives::{ground_m, ClearanceMethod, ModelParts, SegmentData};
use crate::threat::{beyond_reach, point_segment_distance};
use crate::wind::heading_deviation_rad;
use terrain::clearance::{FastBilinear, Point3};
use terrain::exact_clearance::{
    segment_min_agl_exact_with, segment_min_agl_pyramid_with, VoidCells,
};

/// Points closer than this (m, 3-D) are merged before evaluation (spec §3a).
pub const MERGE_DISTANCE_M: f64 = 1e-3;
/// Number of arc-length samples of F3 (spec §3a).
pub const ALTITUDE_SAMPLES: usize = 128;

/// Reusable buffers of one evaluation (no allocation once sized).
#[derive(Debug, Default, Clone)]
pub(crate) struct FlownScratch {
    /// x, y, absolute z of every input point: start, nodes, goal (m).
    pub pts: Vec<[f64; 3]>,
    /// AGL of every input point (m).
    pub agl: Vec<f64>,
    /// Ground height of every input point (m).
    pub ground: Vec<f64>,
    /// Indices into `pts` of the simplified (flown) path.
    pub kept: Vec<usize>,
    /// The flown points (x, y, absolute z).
    pub flown: Vec<[f64; 3]>,
    /// The flown segments.
    pub seg: Vec<SegmentData>,
    /// Turning angle at each counted joint (rad).
    pub turn: Vec<f64>,
    /// Cumulative 3-D length at each flown point (m).
    cum: Vec<f64>,
    /// Cut positions (wind pieces, clearance cells).
    cuts: Vec<f64>,
}

/// Objectives, raw and dimensionless amounts of the five model groups.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct FlownTotals {
    pub f: [f64; 5],
    /// threat, clearance, turn, climb, wind (m / rad).
    pub raw: [f64; 5],
    /// The same, dimensionless.
    pub amounts: [f64; 5],
    /// Horizontal length over DEM void cells (m; the `void` group's raw amount).
    pub void_m: f64,
}

impl ModelParts<'_> {
    /// Revision 2: fills `s` from the path `start, nodes, goal` and returns the totals.
    pub(crate) fn evaluate_flown(
        &self,
        start: PlanPoint,
        nodes: &[PlanPoint],
        goal: PlanPoint,
        dem_max_m: f64,
        s: &mut FlownScratch,
    ) -> FlownTotals {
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
        simplify(&s.pts, &mut s.kept);
        s.flown.clear();
        s.flown.extend(s.kept.iter().map(|&i| s.pts[i]));
        let u = self.uav;
        let mut t = FlownTotals::default();

        // Segments: geometry, exact clearance; cumulative length.
        s.seg.clear();
        s.cum.clear();
        s.cum.push(0.0);
        let mut min_agl = f64::INFINITY;
        for k in 0..s.flown.len().saturating_sub(1) {
            let (a, b) = (s.flown[k], s.flown[k + 1]);
            let (dx, dy, dz) = (b[0] - a[0], b[1] - a[1], b[2] - a[2]);
            let horizontal_m = (dx * dx + dy * dy).sqrt();
            let length_m = (dx * dx + dy * dy + dz * dz).sqrt();
            let seg_min = self.segment_min_agl(a, b);
            min_agl = min_agl.min(seg_min);
            s.cum.push(s.cum[k] + length_m);
            s.seg.push(SegmentData {
                horizontal_m,
                length_m,
                climb_rad: dz.atan2(horizontal_m),
                min_agl_m: seg_min,
                clearance_deficit_m: (u.min_clearance_m - seg_min).max(0.0),
                ..SegmentData::default()
            });
        }
        let length = *s.cum.last().unwrap_or(&0.0);
        t.f[0] = length;
        if self.dem.first_nodata_cell().is_some() {
            t.void_m = s
                .flown
                .windows(2)
                .map(|w| {
                    self.dem.void_length_m(
                        terrain::LocalPoint::new(w[0][0], w[0][1]),
                        terrain::LocalPoint::new(w[1][0], w[1][1]),
                    )
                })
                .sum();
        }

        // F2 and the threat group: each threat's distance to the whole path.
        let (dd, ss) = (u.diameter_m, u.safety_distance_m);
        for &(cx, cy, r) in self.threats {
            let reach = r + dd + ss;
            let mut d_min = f64::INFINITY;
            for (k, w) in s.flown.windows(2).enumerate() {
                let (a, b) = (w[0], w[1]);
                if beyond_reach(cx, cy, a[0], a[1], b[0], b[1], reach) {
                    continue;
                }
                let d = point_segment_distance(cx, cy, a[0], a[1], b[0], b[1]);
                d_min = d_min.min(d);
                let seg = &mut s.seg[k];
                seg.threat_cost_m += (reach - d).max(0.0);
                seg.collision_depth_m += (r + dd - d).max(0.0);
            }
            t.f[1] += (reach - d_min).max(0.0);
            let depth = (r + dd - d_min).max(0.0);
            t.raw[0] += depth;
            t.amounts[0] += normalize(depth, r + dd);
        }

        // F3: arc-length samples of the whole path.
        if length > 0.0 {
            let fast = FastBilinear::new(self.dem);
            let ground = |x: f64, y: f64| match &fast {
                Some(f) => f.height(x, y),
                None => ground_m(self.dem, x, y, dem_max_m),
            };
            let mut k = 0;
            let mut inv_len = 0.0;
            let mut inv_for = usize::MAX;
            let mut sum = 0.0;
            for i in 0..ALTITUDE_SAMPLES {
                let at = (i as f64 + 0.5) * length / ALTITUDE_SAMPLES as f64;
                while k + 1 < s.seg.len() && s.cum[k + 1] < at {
                    k += 1;
                }
                let (a, b) = (s.flown[k], s.flown[k + 1]);
                if inv_for != k {
                    let len_k = s.seg[k].length_m;
                    inv_len = if len_k > 0.0 { 1.0 / len_k } else { 0.0 };
                    inv_for = k;
                }
                let f = ((at - s.cum[k]) * inv_len).clamp(0.0, 1.0);
                let (x, y, z) = (
                    a[0] + (b[0] - a[0]) * f,
                    a[1] + (b[1] - a[1]) * f,
                    a[2] + (b[2] - a[2]) * f,
                );
                let agl = z - ground(x, y);
                sum += (agl - self.band_mid_m).abs();
            }
            t.f[2] = sum / ALTITUDE_SAMPLES as f64;
        } else {
            t.f[2] = (s.agl[0] - self.band_mid_m).abs();
        }

        // F4, turn and climb groups.
        s.turn.clear();
        let mut prev_dir: Option<[f64; 2]> = None;
        let (mut turn_sum, mut climb_change, mut climb_over) = (0.0, 0.0, 0.0);
        for (k, w) in s.flown.windows(2).enumerate() {
            let seg = s.seg[k];
            if k > 0 {
                climb_change += (seg.climb_rad - s.seg[k - 1].climb_rad).abs();
            }
            if length > 0.0 {
                climb_over +=
                    seg.length_m / length * (seg.climb_rad.abs() - u.max_climb_rad).max(0.0);
            }
            if seg.horizontal_m == 0.0 {
                continue; // vertical: no heading; the turn is taken across the run
            }
            let dir = [w[1][0] - w[0][0], w[1][1] - w[0][1]];
            if let Some(p) = prev_dir {
                let cross = p[0] * dir[1] - p[1] * dir[0];
                let dot = p[0] * dir[0] + p[1] * dir[1];
                let theta = cross.abs().atan2(dot);
                s.turn.push(theta);
                turn_sum += theta;
                t.raw[2] += (theta - u.max_turn_rad).max(0.0);
            }
            prev_dir = Some(dir);
        }
        t.f[3] = self.turn_a1 * turn_sum + self.climb_a2 * climb_change;
        t.raw[3] = climb_over;

        // F5 and the wind group: pieces cut at the wind-grid lines.
        let horizontal_total: f64 = s.seg.iter().map(|g| g.horizontal_m).sum();
        if !self.wind.is_calm() && horizontal_total > 0.0 {
            let (mut weighted, mut over) = (0.0, 0.0);
            let mut cuts = std::mem::take(&mut s.cuts);
            for (k, w) in s.flown.windows(2).enumerate() {
                let (a, b) = ([w[0][0], w[0][1]], [w[1][0], w[1][1]]);
                let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
                let mut seg_dev = 0.0;
                self.wind.for_each_piece(a, b, &mut cuts, |piece_m, wind| {
                    let dev = heading_deviation_rad(dx, dy, wind, u.airspeed_mps).abs();
                    weighted += piece_m * dev;
                    seg_dev += piece_m * dev;
                    over += piece_m * (dev - u.max_wind_deviation_rad).max(0.0);
                });
                let h = s.seg[k].horizontal_m;
                s.seg[k].wind_deviation_rad = if h > 0.0 { seg_dev / h } else { 0.0 };
            }
            s.cuts = cuts;
            t.f[4] = weighted / horizontal_total;
            t.raw[4] = over / horizontal_total;
        }

        t.raw[1] = (u.min_clearance_m - min_agl).max(0.0);
        t.amounts[1] = normalize(t.raw[1], u.min_clearance_m);
        t.amounts[2] = normalize(t.raw[2], u.max_turn_rad);
        t.amounts[3] = normalize(t.raw[3], u.max_climb_rad);
        t.amounts[4] = normalize(t.raw[4], u.max_wind_deviation_rad);
        t
    }

    /// Lowest AGL of one segment: exact below the requirement (the pyramid may only skip parts
    /// proven higher). Cells with a NoData corner are left out: flying over voids is the `void`
    /// group's business. Unreachable failures (non-finite points) count as AGL 0.
    fn segment_min_agl(&self, a: [f64; 3], b: [f64; 3]) -> f64 {
        let pa = Point3::new(a[0], a[1], a[2]);
        let pb = Point3::new(b[0], b[1], b[2]);
        let r = match (self.clearance, self.pyramid) {
            (ClearanceMethod::Pyramid, Some(p)) => segment_min_agl_pyramid_with(
                p,
                self.dem,
                pa,
                pb,
                self.uav.min_clearance_m,
                VoidCells::Skip,
            ),
            _ => segment_min_agl_exact_with(self.dem, pa, pb, VoidCells::Skip),
        };
        r.map_or(0.0, |m| m.min_agl_m)
    }
}

/// Indices of the points kept when consecutive points closer than [`MERGE_DISTANCE_M`] merge:
/// the first of a run stays, except that the goal replaces a node it merges with (the start
/// and the goal are always kept; a path whose start and goal merge keeps both).
pub(crate) fn simplify(pts: &[[f64; 3]], kept: &mut Vec<usize>) {
    kept.clear();
    let Some(last) = pts.len().checked_sub(1) else {
        return;
    };
    kept.push(0);
    let close = |p: [f64; 3], q: [f64; 3]| {
        let (dx, dy, dz) = (p[0] - q[0], p[1] - q[1], p[2] - q[2]);
        dx * dx + dy * dy + dz * dz < MERGE_DISTANCE_M * MERGE_DISTANCE_M
    };
    for i in 1..=last {
        let prev = kept[kept.len() - 1];
        if !close(pts[i], pts[prev]) {
            kept.push(i);
        } else if i == last && prev != 0 {
            let n = kept.len();
            kept[n - 1] = i;
        } else if i == last {
            kept.push(i);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn simplify_merges_runs_and_keeps_the_ends() {
        let p = |x: f64| [x, 0.0, 0.0];
        let mut kept = Vec::new();
        simplify(
            &[p(0.0), p(0.0), p(0.0004), p(5.0), p(5.0), p(10.0)],
            &mut kept,
        );
        assert_eq!(kept, vec![0, 3, 5]);
        // A node on top of the goal: the goal replaces it.
        simplify(&[p(0.0), p(5.0), p(9.9999), p(10.0)], &mut kept);
        assert_eq!(kept, vec![0, 1, 3]);
        // Everything on the start: start and goal.
        simplify(&[p(0.0), p(0.0), p(0.0), p(10.0)], &mut kept);
        assert_eq!(kept, vec![0, 3]);
        simplify(&[p(0.0), p(0.0)], &mut kept);
        assert_eq!(kept, vec![0, 1]);
    }
}
