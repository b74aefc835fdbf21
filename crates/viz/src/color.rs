//! Colours: the terrain colour map and hillshading (every other colour is in
//! [`crate::palette`]).
//!
//! The colour map runs from low green through ochre and brown to pale grey, the usual reading of
//! a relief map; hillshading uses the standard illumination from the north-west (azimuth 315°,
//! 45° above the horizon), so ridges and valleys read at a glance in the top view (paper Fig. 12).

use crate::grid::HeightGrid;

/// Colour stops of the terrain colour map, positions in [0, 1].
const TERRAIN_STOPS: [(f64, [u8; 3]); 6] = [
    (0.00, [38, 115, 77]),
    (0.20, [94, 158, 84]),
    (0.45, [196, 196, 122]),
    (0.65, [184, 143, 92]),
    (0.85, [140, 104, 80]),
    (1.00, [236, 232, 226]),
];

/// The colour map's stops `(position in [0, 1], RGB)`, e.g. for the HTML report's colour scale.
pub fn terrain_stops() -> &'static [(f64, [u8; 3])] {
    &TERRAIN_STOPS
}

pub use crate::palette::{series_color, SERIES as PALETTE};

/// A closed interval of values mapped onto the colour map.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ValueRange {
    /// Value drawn with the first colour.
    pub lo: f64,
    /// Value drawn with the last colour.
    pub hi: f64,
}

impl ValueRange {
    /// A range from `lo` to `hi`, widened to 1 unit when degenerate (flat terrain).
    pub fn new(lo: f64, hi: f64) -> Self {
        if hi - lo < 1e-9 {
            Self {
                lo: lo - 0.5,
                hi: lo + 0.5,
            }
        } else {
            Self { lo, hi }
        }
    }

    /// Position of `v` in the range, clamped to [0, 1].
    pub fn normalize(&self, v: f64) -> f64 {
        ((v - self.lo) / (self.hi - self.lo)).clamp(0.0, 1.0)
    }
}

/// The terrain colour at position `t` ∈ [0, 1] (clamped; NaN gives the lowest colour).
pub fn terrain_color(t: f64) -> [u8; 3] {
    let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) };
    for w in TERRAIN_STOPS.windows(2) {
        let ((t0, c0), (t1, c1)) = (w[0], w[1]);
        if t <= t1 {
            let f = (t - t0) / (t1 - t0);
            let mix =
                |a: u8, b: u8| (f64::from(a) + f * (f64::from(b) - f64::from(a))).round() as u8;
            return [mix(c0[0], c1[0]), mix(c0[1], c1[1]), mix(c0[2], c1[2])];
        }
    }
    TERRAIN_STOPS[TERRAIN_STOPS.len() - 1].1
}

/// Scales a colour's brightness by `f` (0 = black, 1 = unchanged).
pub fn shade(c: [u8; 3], f: f64) -> [u8; 3] {
    let f = f.clamp(0.0, 1.5);
    c.map(|v| (f64::from(v) * f).round().clamp(0.0, 255.0) as u8)
}

/// Hillshade of every grid cell in [0, 1] (1 = facing the light), by central differences.
///
/// Illumination from azimuth 315° (north-west), altitude 45°; gaps give 1 (no shading).
pub fn hillshade(g: &HeightGrid, z_factor: f64) -> Vec<f64> {
    let (az, alt) = (315f64.to_radians(), 45f64.to_radians());
    // Light direction in (east, north, up).
    let light = [az.sin() * alt.cos(), az.cos() * alt.cos(), alt.sin()];
    let (dx, dy) = (g.cell_width_m(), g.cell_height_m());
    let h = |r: usize, c: usize| g.at(r.min(g.rows - 1), c.min(g.cols - 1));
    let mut out = Vec::with_capacity(g.rows * g.cols);
    for r in 0..g.rows {
        for c in 0..g.cols {
            let (cl, cr) = (c.saturating_sub(1), (c + 1).min(g.cols - 1));
            let (rn, rs) = (r.saturating_sub(1), (r + 1).min(g.rows - 1));
            let dzdx = (h(r, cr) - h(r, cl)) / (dx * (cr - cl).max(1) as f64) * z_factor;
            // Row index grows southwards, so north minus south over the distance.
            let dzdy = (h(rn, c) - h(rs, c)) / (dy * (rs - rn).max(1) as f64) * z_factor;
            let n = [-dzdx, -dzdy, 1.0];
            let len = (n[0] * n[0] + n[1] * n[1] + 1.0).sqrt();
            let v = (n[0] * light[0] + n[1] * light[1] + n[2] * light[2]) / len;
            out.push(if v.is_finite() {
                v.clamp(0.0, 1.0)
            } else {
                1.0
            });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colour_map_ends_and_clamping() {
        assert_eq!(terrain_color(0.0), TERRAIN_STOPS[0].1);
        assert_eq!(terrain_color(1.0), TERRAIN_STOPS[5].1);
        assert_eq!(terrain_color(-3.0), terrain_color(0.0));
        assert_eq!(terrain_color(7.0), terrain_color(1.0));
        assert_eq!(terrain_color(f64::NAN), terrain_color(0.0));
        let r = ValueRange::new(100.0, 300.0);
        assert_eq!(r.normalize(100.0), 0.0);
        assert_eq!(r.normalize(200.0), 0.5);
        assert_eq!(r.normalize(400.0), 1.0);
        let flat = ValueRange::new(5.0, 5.0);
        assert!(flat.hi > flat.lo && flat.normalize(5.0) == 0.5);
    }

    #[test]
    fn hillshade_lights_north_west_slopes() {
        // A plane rising towards the east faces west, towards the light from the north-west, so it
        // is brighter than one rising towards the west.
        let mk = |sign: f64| HeightGrid {
            rows: 3,
            cols: 3,
            width_m: 3.0,
            height_m: 3.0,
            heights_m: (0..9).map(|k| sign * (k % 3) as f64).collect(),
        };
        let rising_east = hillshade(&mk(1.0), 1.0);
        let rising_west = hillshade(&mk(-1.0), 1.0);
        assert!(
            rising_east[4] > rising_west[4],
            "{} {}",
            rising_east[4],
            rising_west[4]
        );
        let flat = hillshade(&mk(0.0), 1.0);
        assert!((flat[4] - 45f64.to_radians().sin()).abs() < 1e-12);
    }
}
