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

impl WindMap {
    /// The region holding a point under revision 2's rule (spec §3a F5): a point on a grid line
    /// belongs to the region east or north of it; off the map, the nearest region.
    #[inline]
    fn region_east_north(&self, x_m: f64, y_m: f64) -> WindVector {
        let (rows, cols) = (self.field.rows, self.field.cols);
        let col = ((x_m / self.width_m * cols as f64).max(0.0) as usize).min(cols - 1);
        // Rows count from the north: ⌈v⌉ − 1 puts a point on a line into the northern region.
        let v = (self.height_m - y_m) / self.height_m * rows as f64;
        let row = if v <= 0.0 {
            0
        } else {
            (v.ceil() as usize).saturating_sub(1).min(rows - 1)
        };
        self.field.vectors[row * cols + col]
    }

    /// Splits the horizontal segment `(ax, ay) → (bx, by)` at the region boundaries and calls
    /// `piece(horizontal_length_m, wind)` for each piece in order (spec §3a F5: each piece
    /// uses the wind of the region it lies in). A zero-length segment gives no piece.
    pub fn for_each_piece(
        &self,
        a: [f64; 2],
        b: [f64; 2],
        cuts: &mut Vec<f64>,
        mut piece: impl FnMut(f64, WindVector),
    ) {
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len = (dx * dx + dy * dy).sqrt();
        if len == 0.0 {
            return;
        }
        let (rows, cols) = (self.field.rows, self.field.cols);
        cuts.clear();
        cuts.push(0.0);
        if dx != 0.0 {
            let cw = self.width_m / cols as f64;
            for k in 1..cols {
                let t = (k as f64 * cw - a[0]) / dx;
                if t > 0.0 && t < 1.0 {
                    cuts.push(t);
                }
            }
        }
        if dy != 0.0 {
            let ch = self.height_m / rows as f64;
            for r in 1..rows {
                let t = (self.height_m - r as f64 * ch - a[1]) / dy;
                if t > 0.0 && t < 1.0 {
                    cuts.push(t);
                }
            }
        }
        if cuts.len() > 2 {
            cuts.sort_unstable_by(f64::total_cmp);
        }
        cuts.push(1.0);
        for w in cuts.windows(2) {
            let (t0, t1) = (w[0], w[1]);
            if t1 <= t0 {
                continue;
            }
            let tm = 0.5 * (t0 + t1);
            piece(
                len * (t1 - t0),
                self.region_east_north(a[0] + dx * tm, a[1] + dy * tm),
            );
        }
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
    fn pieces_split_at_region_lines() {
        let v = |e: f64| WindVector {
            east_mps: e,
            north_mps: 0.0,
        };
        let field = WindField {
            rows: 2,
            cols: 2,
            vectors: vec![v(1.0), v(2.0), v(3.0), v(4.0)],
        };
        let m = WindMap::new(field, 100.0, 50.0);
        let mut cuts = Vec::new();
        let mut got = Vec::new();
        // South-west to north-east through the centre: two pieces, SW then NE.
        m.for_each_piece([0.0, 0.0], [100.0, 50.0], &mut cuts, |l, w| {
            got.push((l, w.east_mps))
        });
        let half = (50f64 * 50.0 + 25.0 * 25.0).sqrt();
        assert_eq!(got.len(), 2);
        assert!((got[0].0 - half).abs() < 1e-9 && got[0].1 == 3.0);
        assert!((got[1].0 - half).abs() < 1e-9 && got[1].1 == 2.0);
        // Along the horizontal grid line y = 25: the northern regions; along x = 50: the east.
        got.clear();
        m.for_each_piece([10.0, 25.0], [90.0, 25.0], &mut cuts, |l, w| {
            got.push((l, w.east_mps))
        });
        assert_eq!(got, vec![(40.0, 1.0), (40.0, 2.0)]);
        got.clear();
        m.for_each_piece([50.0, 5.0], [50.0, 45.0], &mut cuts, |l, w| {
            got.push((l, w.east_mps))
        });
        assert_eq!(got, vec![(20.0, 4.0), (20.0, 2.0)]);
        got.clear();
        m.for_each_piece([5.0, 5.0], [5.0, 5.0], &mut cuts, |l, w| {
            got.push((l, w.east_mps))
        });
        assert!(got.is_empty());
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
