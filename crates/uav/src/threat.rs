//! Threat cylinders and the planar point-to-segment distance (spec `uav-model.md` §3 F2, §4
//! "threat"; paper §2.2 Eq. for the threat cost; SPSO's `DistP2S`).
//!
//! A threat is an infinitely tall vertical cylinder `(centre, R)`. For a segment at planar
//! distance `d` from the centre, with UAV diameter `D` and safety distance `S`:
//! `d > R + D + S` → 0; `R + D ≤ d ≤ R + D + S` → `R + D + S − d`; `d < R + D` → collision.

/// Planar distance from `(px, py)` to the segment `a–b` (frame units).
///
/// Coincident endpoints: the distance to that point. Foot of the perpendicular on the segment:
/// the perpendicular distance `|ab × ap| / |ab|`. Otherwise: the nearer endpoint (oracle
/// README, J2).
#[inline]
pub fn point_segment_distance(px: f64, py: f64, ax: f64, ay: f64, bx: f64, by: f64) -> f64 {
    let (abx, aby) = (bx - ax, by - ay);
    let (apx, apy) = (px - ax, py - ay);
    let len2 = abx * abx + aby * aby;
    if len2 == 0.0 {
        return (apx * apx + apy * apy).sqrt();
    }
    let (bpx, bpy) = (px - bx, py - by);
    // Foot on the segment ⇔ both end angles are non-obtuse.
    let at_a = abx * apx + aby * apy;
    let at_b = -(abx * bpx + aby * bpy);
    if at_a >= 0.0 && at_b >= 0.0 {
        (abx * apy - aby * apx).abs() / len2.sqrt()
    } else {
        (apx * apx + apy * apy).min(bpx * bpx + bpy * bpy).sqrt()
    }
}

/// True when `(px, py)` is certainly farther than `reach` from the segment `a–b`: it lies more
/// than `reach` outside the segment's bounding box along x or y. A cheap exact pre-test that
/// lets most (segment, threat) pairs skip [`point_segment_distance`].
#[inline]
pub fn beyond_reach(px: f64, py: f64, ax: f64, ay: f64, bx: f64, by: f64, reach: f64) -> bool {
    px + reach < ax.min(bx)
        || px - reach > ax.max(bx)
        || py + reach < ay.min(by)
        || py - reach > ay.max(by)
}

/// What one (segment, threat) pair contributes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ThreatContact {
    /// Farther than `R + D + S`: no cost.
    Clear,
    /// Inside the danger ring: cost `R + D + S − d` (frame units).
    Danger(f64),
    /// Closer than `R + D`: depth `R + D − d` (> 0, frame units).
    Collision(f64),
}

/// Classifies a planar distance `d` against a threat of radius `r` (spec §3 F2).
#[inline]
pub fn classify(d: f64, r: f64, diameter: f64, safety: f64) -> ThreatContact {
    if d > r + diameter + safety {
        ThreatContact::Clear
    } else if d < r + diameter {
        ThreatContact::Collision(r + diameter - d)
    } else {
        ThreatContact::Danger(r + diameter + safety - d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_cases() {
        // Perpendicular foot inside.
        assert_eq!(point_segment_distance(5.0, 3.0, 0.0, 0.0, 10.0, 0.0), 3.0);
        // Beyond b: nearer endpoint.
        assert_eq!(point_segment_distance(13.0, 4.0, 0.0, 0.0, 10.0, 0.0), 5.0);
        // Before a.
        assert_eq!(point_segment_distance(-3.0, -4.0, 0.0, 0.0, 10.0, 0.0), 5.0);
        // Degenerate segment.
        assert_eq!(point_segment_distance(3.0, 4.0, 0.0, 0.0, 0.0, 0.0), 5.0);
    }

    #[test]
    fn classification_edges() {
        assert_eq!(classify(91.0, 80.0, 1.0, 10.0), ThreatContact::Danger(0.0));
        assert_eq!(classify(81.0, 80.0, 1.0, 10.0), ThreatContact::Danger(10.0));
        assert_eq!(classify(91.5, 80.0, 1.0, 10.0), ThreatContact::Clear);
        assert_eq!(
            classify(80.5, 80.0, 1.0, 10.0),
            ThreatContact::Collision(0.5)
        );
    }
}
