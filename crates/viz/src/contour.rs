//! Contour lines of a [`HeightGrid`] by marching squares, and "nice" contour levels.
//!
//! The grid's cell centres are the nodes; each square of four nodes is cut where the level
//! crosses its edges (linear interpolation). Saddles are split by the square's mean. Squares
//! touching a gap (NaN) are skipped, so no contour is invented over NoData.

use crate::grid::HeightGrid;

/// One contour segment in the model frame: `[(x_m, y_m), (x_m, y_m)]`.
pub type Segment = [(f64, f64); 2];

/// Round contour levels strictly inside `(lo, hi)`, about `target` of them, on a 1-2-5 step.
///
/// ```
/// // A 218 m span in about 10 steps: 21.8 m rounds up to a 50 m step.
/// assert_eq!(viz::contour::nice_levels(63.0, 281.0, 10), vec![100.0, 150.0, 200.0, 250.0]);
/// ```
pub fn nice_levels(lo: f64, hi: f64, target: usize) -> Vec<f64> {
    if !(lo.is_finite() && hi.is_finite()) || hi <= lo || target == 0 {
        return Vec::new();
    }
    let step = nice_step((hi - lo) / target as f64);
    // Multiples of the step (not a running sum, which would drift off round numbers).
    let first = (lo / step).floor() as i64;
    (first..)
        .map(|k| k as f64 * step)
        .take_while(|&v| v < hi)
        .filter(|&v| v > lo)
        .collect()
}

/// The 1-2-5 × 10^k number nearest above `raw`.
pub fn nice_step(raw: f64) -> f64 {
    let mag = 10f64.powf(raw.log10().floor());
    let f = raw / mag;
    let m = if f <= 1.0 {
        1.0
    } else if f <= 2.0 {
        2.0
    } else if f <= 5.0 {
        5.0
    } else {
        10.0
    };
    m * mag
}

/// Contour segments of `g` at `level`.
pub fn contour_segments(g: &HeightGrid, level: f64) -> Vec<Segment> {
    let mut out = Vec::new();
    if g.rows < 2 || g.cols < 2 {
        return out;
    }
    for r in 0..g.rows - 1 {
        for c in 0..g.cols - 1 {
            // Corners counter-clockwise from the south-west: (r+1,c), (r+1,c+1), (r,c+1), (r,c).
            let idx = [(r + 1, c), (r + 1, c + 1), (r, c + 1), (r, c)];
            let v = idx.map(|(i, j)| g.at(i, j));
            if v.iter().any(|x| !x.is_finite()) {
                continue;
            }
            let p = idx.map(|(i, j)| (g.x_of_col(j), g.y_of_row(i)));
            let above = v.map(|x| x >= level);
            let cut = |a: usize, b: usize| {
                let t = (level - v[a]) / (v[b] - v[a]);
                (
                    p[a].0 + t * (p[b].0 - p[a].0),
                    p[a].1 + t * (p[b].1 - p[a].1),
                )
            };
            // Crossing points on the four edges (edge k joins corner k and k+1).
            let mut pts: Vec<(usize, (f64, f64))> = Vec::with_capacity(4);
            for k in 0..4 {
                let l = (k + 1) % 4;
                if above[k] != above[l] {
                    pts.push((k, cut(k, l)));
                }
            }
            match pts.len() {
                2 => out.push([pts[0].1, pts[1].1]),
                4 => {
                    // Saddle: join the edges so the centre value decides which corners connect.
                    let centre_above = (v[0] + v[1] + v[2] + v[3]) / 4.0 >= level;
                    if centre_above == above[0] {
                        out.push([pts[0].1, pts[1].1]);
                        out.push([pts[2].1, pts[3].1]);
                    } else {
                        out.push([pts[3].1, pts[0].1]);
                        out.push([pts[1].1, pts[2].1]);
                    }
                }
                _ => {}
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cone() -> HeightGrid {
        let n = 21;
        let mut h = Vec::new();
        for r in 0..n {
            for c in 0..n {
                let (x, y) = (c as f64 - 10.0, r as f64 - 10.0);
                h.push(100.0 - (x * x + y * y).sqrt());
            }
        }
        HeightGrid {
            rows: n,
            cols: n,
            width_m: n as f64,
            height_m: n as f64,
            heights_m: h,
        }
    }

    #[test]
    fn levels_are_inside_the_range_and_evenly_spaced() {
        let lv = nice_levels(12.3, 987.0, 8);
        assert!(!lv.is_empty() && lv.iter().all(|&v| v > 12.3 && v < 987.0));
        // Range 974.7 / 8 = 122 rounds up to a step of 200.
        assert_eq!(lv, vec![200.0, 400.0, 600.0, 800.0]);
        let fine = nice_levels(0.05, 0.95, 9);
        assert_eq!(fine.len(), 9);
        assert_eq!(fine[8], 0.9);
        assert!(nice_levels(5.0, 5.0, 8).is_empty());
        assert_eq!(nice_step(0.013), 0.02);
        assert_eq!(nice_step(7.0), 10.0);
    }

    #[test]
    fn cone_contour_is_a_circle_of_the_right_radius() {
        let g = cone();
        let segs = contour_segments(&g, 95.0);
        assert!(segs.len() > 16);
        for s in &segs {
            for &(x, y) in s {
                // Cell centres sit at 0.5 + index, the apex at (10.5, 10.5); radius 5 m.
                let r = ((x - 10.5).powi(2) + (y - 10.5).powi(2)).sqrt();
                assert!((r - 5.0).abs() < 0.3, "point ({x}, {y}) at radius {r}");
            }
        }
        assert!(contour_segments(&g, 1000.0).is_empty());
    }
}
