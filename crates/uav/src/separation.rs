//! Closest approach of two timed polylines (spec `uav-model.md` §6, paper Table 3 fleets).
//!
//! Both UAVs depart at t = 0 and move linearly between their points; after its last point a UAV
//! hovers there. Between consecutive breakpoints (either path's point times) the relative
//! position `r(t)` is linear, so the minimum of `|r(t)|` on each interval is found exactly
//! (the clamped foot of the perpendicular from the origin to the interval's relative segment);
//! no sampling is involved.

use crate::config::TimedPoint;

/// The closest approach of two paths.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Approach {
    /// Smallest 3-D distance over all times (frame units: metres in the firepath model).
    pub distance: f64,
    /// A time at which it is reached, seconds.
    pub t_s: f64,
}

/// Position on `path` at time `t_s`, advancing the segment cursor `idx` (monotone in `t_s`).
#[inline]
fn position(path: &[TimedPoint], idx: &mut usize, t_s: f64) -> [f64; 3] {
    while *idx + 1 < path.len() && path[*idx + 1].t_s <= t_s {
        *idx += 1;
    }
    let a = path[*idx];
    if *idx + 1 == path.len() || t_s <= a.t_s {
        return [a.x, a.y, a.z_abs_m];
    }
    let b = path[*idx + 1];
    let u = (t_s - a.t_s) / (b.t_s - a.t_s);
    [
        a.x + (b.x - a.x) * u,
        a.y + (b.y - a.y) * u,
        a.z_abs_m + (b.z_abs_m - a.z_abs_m) * u,
    ]
}

/// Minimum of `|r0 + u (r1 − r0)|` over `u ∈ [0, 1]` and the minimizing `u`.
#[inline]
fn interval_min(r0: [f64; 3], r1: [f64; 3]) -> (f64, f64) {
    let d = [r1[0] - r0[0], r1[1] - r0[1], r1[2] - r0[2]];
    let dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    let u = if dd > 0.0 {
        (-(r0[0] * d[0] + r0[1] * d[1] + r0[2] * d[2]) / dd).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let p = [r0[0] + d[0] * u, r0[1] + d[1] * u, r0[2] + d[2] * u];
    ((p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt(), u)
}

/// Exact closest approach of two timed polylines (each non-empty, times non-decreasing and
/// starting at 0; validated by [`crate::PathConfig::validate`]). Allocation-free.
///
/// ```
/// use uav::separation::closest_approach;
/// use uav::TimedPoint;
/// let p = |x: f64, y: f64, t_s: f64| TimedPoint { x, y, z_abs_m: 100.0, t_s };
/// // Head-on along the x axis, 10 m apart sideways: they pass at 10 m at t = 5 s.
/// let a = [p(0.0, 0.0, 0.0), p(100.0, 0.0, 10.0)];
/// let b = [p(100.0, 10.0, 0.0), p(0.0, 10.0, 10.0)];
/// let c = closest_approach(&a, &b);
/// assert!((c.distance - 10.0).abs() < 1e-12 && (c.t_s - 5.0).abs() < 1e-12);
/// ```
pub fn closest_approach(a: &[TimedPoint], b: &[TimedPoint]) -> Approach {
    if a.is_empty() || b.is_empty() {
        return Approach {
            distance: f64::INFINITY,
            t_s: 0.0,
        };
    }
    let (mut ia, mut ib) = (0usize, 0usize);
    let mut t0 = 0.0f64;
    let pa = position(a, &mut ia, t0);
    let pb = position(b, &mut ib, t0);
    let mut r0 = [pa[0] - pb[0], pa[1] - pb[1], pa[2] - pb[2]];
    let mut best = Approach {
        distance: (r0[0] * r0[0] + r0[1] * r0[1] + r0[2] * r0[2]).sqrt(),
        t_s: 0.0,
    };
    loop {
        // The next breakpoint strictly after t0 (cursors already passed every time ≤ t0).
        let next_a = a.get(ia + 1).map(|p| p.t_s).filter(|&t| t > t0);
        let next_b = b.get(ib + 1).map(|p| p.t_s).filter(|&t| t > t0);
        let t1 = match (next_a, next_b) {
            (Some(x), Some(y)) => x.min(y),
            (Some(x), None) | (None, Some(x)) => x,
            (None, None) => break,
        };
        let pa = position(a, &mut ia, t1);
        let pb = position(b, &mut ib, t1);
        let r1 = [pa[0] - pb[0], pa[1] - pb[1], pa[2] - pb[2]];
        let (d, u) = interval_min(r0, r1);
        if d < best.distance {
            best = Approach {
                distance: d,
                t_s: t0 + (t1 - t0) * u,
            };
        }
        r0 = r1;
        t0 = t1;
    }
    best
}
