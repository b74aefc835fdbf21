//! Wind regions and the heading deviation of a segment (spec `uav-model.md` §3 F5, paper §2.3
//! "wind heading deviation").
//!
//! The map extent is split into `rows × cols` equal rectangles (row 0 north), each with a
//! constant wind `w`. A segment with planned horizontal displacement `p` flies for
//! `t = |p| / airspeed`; the air moves it by `w·t`, so it ends at `a = p + w·t`. Its heading
//! deviation is `Δφ = wrap(atan2(a_y, a_x) − atan2(p_y, p_x))` into `(−π, π]`, computed as the
//! signed angle from `p` to `a` in a single `atan2(p × a, p · a)` (the same angle, one
//! transcendental call instead of two; [`wrap_pi`] remains for callers that hold headings).

use crate::config::{WindField, WindVector};
use std::f64::consts::PI;

/// A [`WindField`] laid over a map of `width_m × height_m` (model frame, origin south-west).
#[derive(Debug, Clone, PartialEq)]
pub struct WindMap {
    field: WindField,
    width_m: f64,
    height_m: f64,
    calm: bool,
}

impl WindMap {
    /// Lays `field` (already validated) over the map extent.
    pub fn new(field: WindField, width_m: f64, height_m: f64) -> Self {
        let calm = field
            .vectors
            .iter()
            .all(|v| v.east_mps == 0.0 && v.north_mps == 0.0);
        Self {
            field,
            width_m,
            height_m,
            calm,
        }
    }

    /// True when every region is calm (F5 is then exactly 0).
    pub fn is_calm(&self) -> bool {
        self.calm
    }

    /// The wind at a model-frame point (m); points off the map use the nearest region.
    #[inline]
    pub fn at(&self, x_m: f64, y_m: f64) -> WindVector {
        let cols = self.field.cols;
        let rows = self.field.rows;
        // ⌊v⌋ clamped at 0 equals the truncation of max(v, 0) (NaN included: both give 0), and
        // truncation avoids a libm `floor` call on baseline x86-64.
        let col = ((x_m / self.width_m * cols as f64).max(0.0) as usize).min(cols - 1);
        let row_from_north =
            (((self.height_m - y_m) / self.height_m * rows as f64).max(0.0) as usize).min(rows - 1);
        self.field.vectors[row_from_north * cols + col]
    }
}

/// Wraps an angle into `(−π, π]`.
#[inline]
pub fn wrap_pi(a: f64) -> f64 {
    let mut w = a % (2.0 * PI);
    if w > PI {
        w -= 2.0 * PI;
    } else if w <= -PI {
        w += 2.0 * PI;
    }
    w
}

/// Heading deviation Δφ (radians, in `(−π, π]`) of a segment with horizontal displacement
/// `(px_m, py_m)` flown at `airspeed_mps` in wind `w`; 0 for a zero-length segment.
///
/// ```
/// use uav::wind::heading_deviation_rad;
/// use uav::WindVector;
/// // Flying east at 15 m/s in a 15 m/s northerly-moving air mass drifts 45° to the left.
/// let d = heading_deviation_rad(100.0, 0.0, WindVector { east_mps: 0.0, north_mps: 15.0 }, 15.0);
/// assert!((d - std::f64::consts::FRAC_PI_4).abs() < 1e-12);
/// ```
#[inline]
pub fn heading_deviation_rad(px_m: f64, py_m: f64, w: WindVector, airspeed_mps: f64) -> f64 {
    let len = (px_m * px_m + py_m * py_m).sqrt();
    if len == 0.0 {
        return 0.0;
    }
    let t_s = len / airspeed_mps;
    let ax = px_m + w.east_mps * t_s;
    let ay = py_m + w.north_mps * t_s;
    // The signed angle from p to a in one atan2: atan2(p × a, p · a) ∈ [−π, π]; −π is the same
    // direction as π, reported as π to stay in (−π, π].
    let d = (px_m * ay - py_m * ax).atan2(px_m * ax + py_m * ay);
    if d == -PI {
        PI
    } else {
        d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regions_row_zero_is_north() {
        let field = WindField {
            rows: 2,
            cols: 2,
            vectors: vec![
                WindVector {
                    east_mps: 1.0,
                    north_mps: 0.0,
                },
                WindVector {
                    east_mps: 2.0,
                    north_mps: 0.0,
                },
                WindVector {
                    east_mps: 3.0,
                    north_mps: 0.0,
                },
                WindVector {
                    east_mps: 4.0,
                    north_mps: 0.0,
                },
            ],
        };
        let m = WindMap::new(field, 100.0, 50.0);
        assert_eq!(m.at(10.0, 40.0).east_mps, 1.0); // north-west
        assert_eq!(m.at(90.0, 40.0).east_mps, 2.0); // north-east
        assert_eq!(m.at(10.0, 10.0).east_mps, 3.0); // south-west
        assert_eq!(m.at(90.0, 10.0).east_mps, 4.0); // south-east
        assert_eq!(m.at(1e9, -1e9).east_mps, 4.0); // off the map: nearest region
        assert_eq!(m.at(-1e9, 1e9).east_mps, 1.0);
        assert_eq!(m.at(-0.4, 49.9).east_mps, 1.0); // just west of the map, north row
        assert_eq!(m.at(50.0, 25.0).east_mps, 4.0); // region edges belong to the east/south
        assert_eq!(m.at(f64::NAN, f64::NAN).east_mps, 1.0); // as ⌊NaN⌋.max(0) did
    }

    #[test]
    fn wrap_and_tailwind() {
        assert!((wrap_pi(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-12);
        assert_eq!(wrap_pi(-PI), PI);
        let tail = WindVector {
            east_mps: 5.0,
            north_mps: 0.0,
        };
        assert_eq!(heading_deviation_rad(50.0, 0.0, tail, 15.0), 0.0);
        assert_eq!(heading_deviation_rad(0.0, 0.0, tail, 15.0), 0.0);
    }
}
