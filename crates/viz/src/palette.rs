//! The one palette of every figure and of the report page (issue 17: "colours from one palette
//! module where drone colours can never be confused with threat red or wind blue").
//!
//! - Threats are red ([`THREAT`]) and their safety ring `R + D + S` (spec `uav-model.md` §3, F2)
//!   orange ([`SAFETY_RING`]); wind is blue ([`WIND`]).
//! - Drone `i` is always [`drone_color`]`(i)`: in the 3-D, top, side and front figures, in the
//!   report's scene, fronts and parallel coordinates. The five drone colours avoid red and blue
//!   and stay apart from each other and from threat red and wind blue for normal vision and
//!   for the two red–green colour-vision deficiencies, simulated with the full-severity
//!   matrices of Machado, Oliveira & Fernandes (2009), "A physiologically-based model for
//!   simulation of color vision deficiency", IEEE TVCG 15(6) — see [`simulate`] and the tests,
//!   which require a CIELAB distance (ΔE*76) of at least [`MIN_DELTA_E`] for every pair.
//! - A selected alternative keeps its drone's colour (drawn wider), so a colour always means
//!   one drone.

/// Threat (no-fly) columns and circles.
pub const THREAT: [u8; 3] = [200, 30, 30];
/// The safety ring `R + D + S` around each threat (F2 cost starts there).
pub const SAFETY_RING: [u8; 3] = [235, 125, 35];
/// Wind arrows and cones.
pub const WIND: [u8; 3] = [20, 60, 160];
/// The soft preferred altitude band (side view).
pub const BAND: [u8; 3] = [120, 175, 120];
/// The hard minimum-clearance line (side view).
pub const HARD_LIMIT: [u8; 3] = [110, 0, 50];
/// Infeasible members of a Pareto front.
pub const INFEASIBLE: [u8; 3] = [128, 128, 128];
/// Text and outlines (chosen / selected markers).
pub const INK: [u8; 3] = [0, 0, 0];

/// Drone colours, in fleet order (cycling after five): gold, pink, near-black, violet, bluish
/// green. All read on the terrain colours and on a white background; a sixth colour far enough
/// from these, red and blue under both simulations is blue, so a sixth drone repeats gold.
pub const DRONES: [[u8; 3]; 5] = [
    [240, 200, 20],
    [220, 90, 180],
    [30, 30, 30],
    [150, 100, 255],
    [0, 158, 115],
];

/// Colours of algorithms in a front comparison (paper Fig. 15), where no terrain, threat or
/// wind is drawn: the Tableau 10 palette (public-domain data).
pub const SERIES: [[u8; 3]; 10] = [
    [31, 119, 180],
    [214, 39, 40],
    [148, 103, 189],
    [255, 127, 14],
    [23, 190, 207],
    [227, 119, 194],
    [44, 160, 44],
    [140, 86, 75],
    [188, 189, 34],
    [127, 127, 127],
];

/// The `i`-th algorithm colour of a comparison (cycling).
pub fn series_color(i: usize) -> [u8; 3] {
    SERIES[i % SERIES.len()]
}

/// Smallest ΔE*76 the tests require between two drone colours, or a drone colour and threat
/// red / wind blue, under normal vision, deuteranopia and protanopia.
pub const MIN_DELTA_E: f64 = 25.0;

/// The colour of drone `i` (0-based fleet index), the same in every figure and the page.
pub fn drone_color(i: usize) -> [u8; 3] {
    DRONES[i % DRONES.len()]
}

/// `rgb(r,g,b)` for CSS and plotly.
pub fn css(c: [u8; 3]) -> String {
    format!("rgb({},{},{})", c[0], c[1], c[2])
}

/// A colour-vision deficiency to simulate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Deficiency {
    /// Missing M cones (the commonest red–green deficiency).
    Deuteranopia,
    /// Missing L cones.
    Protanopia,
}

/// Machado et al. (2009), Table 1, severity 1.0 (applied to linear RGB).
const DEUTERANOPIA: [[f64; 3]; 3] = [
    [0.367_322, 0.860_646, -0.227_968],
    [0.280_085, 0.672_501, 0.047_413],
    [-0.011_820, 0.042_940, 0.968_881],
];
const PROTANOPIA: [[f64; 3]; 3] = [
    [0.152_286, 1.052_583, -0.204_868],
    [0.114_503, 0.786_281, 0.099_216],
    [-0.003_882, -0.048_116, 1.051_998],
];

fn to_linear(c: u8) -> f64 {
    let v = f64::from(c) / 255.0;
    if v <= 0.040_45 {
        v / 12.92
    } else {
        ((v + 0.055) / 1.055).powf(2.4)
    }
}

fn from_linear(v: f64) -> u8 {
    let v = v.clamp(0.0, 1.0);
    let s = if v <= 0.003_130_8 {
        12.92 * v
    } else {
        1.055 * v.powf(1.0 / 2.4) - 0.055
    };
    (s * 255.0).round() as u8
}

/// How `c` looks with the deficiency `d` (Machado 2009 matrix on linear sRGB).
pub fn simulate(c: [u8; 3], d: Deficiency) -> [u8; 3] {
    let m = match d {
        Deficiency::Deuteranopia => &DEUTERANOPIA,
        Deficiency::Protanopia => &PROTANOPIA,
    };
    let l = c.map(to_linear);
    let row = |r: &[f64; 3]| from_linear(r[0] * l[0] + r[1] * l[1] + r[2] * l[2]);
    [row(&m[0]), row(&m[1]), row(&m[2])]
}

/// CIELAB (D65) of an sRGB colour.
pub fn lab(c: [u8; 3]) -> [f64; 3] {
    let [r, g, b] = c.map(to_linear);
    let x = (0.412_4 * r + 0.357_6 * g + 0.180_5 * b) / 0.950_47;
    let y = 0.212_6 * r + 0.715_2 * g + 0.072_2 * b;
    let z = (0.019_3 * r + 0.119_2 * g + 0.950_5 * b) / 1.088_83;
    let f = |t: f64| {
        if t > 216.0 / 24_389.0 {
            t.cbrt()
        } else {
            (24_389.0 / 27.0 * t + 16.0) / 116.0
        }
    };
    let (fx, fy, fz) = (f(x), f(y), f(z));
    [116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)]
}

/// ΔE*76: Euclidean distance in CIELAB.
pub fn delta_e(a: [u8; 3], b: [u8; 3]) -> f64 {
    let (p, q) = (lab(a), lab(b));
    ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
}

/// The smallest ΔE*76 between `a` and `b` over normal vision, deuteranopia and protanopia.
pub fn worst_delta_e(a: [u8; 3], b: [u8; 3]) -> f64 {
    [Deficiency::Deuteranopia, Deficiency::Protanopia]
        .iter()
        .map(|&d| delta_e(simulate(a, d), simulate(b, d)))
        .fold(delta_e(a, b), f64::min)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn machado_matrices_keep_grey_and_merge_red_with_green() {
        // Each row sums to 1: greys are unchanged (up to rounding).
        for m in [&DEUTERANOPIA, &PROTANOPIA] {
            for r in m.iter() {
                assert!((r.iter().sum::<f64>() - 1.0).abs() < 1e-3, "{r:?}");
            }
        }
        for g in [0u8, 60, 128, 200, 255] {
            let s = simulate([g, g, g], Deficiency::Deuteranopia);
            assert!(s.iter().all(|&v| v.abs_diff(g) <= 1), "{g}: {s:?}");
        }
        // The confusion the simulation exists for: pure red and a green of similar lightness
        // are far apart for normal vision and close for a deuteranope.
        let (red, green) = ([200, 40, 40], [110, 110, 0]);
        assert!(delta_e(red, green) > 60.0);
        let d = delta_e(
            simulate(red, Deficiency::Deuteranopia),
            simulate(green, Deficiency::Deuteranopia),
        );
        assert!(d < 20.0, "deuteranopic ΔE {d}");
        // Known CIELAB values: white L* = 100, black 0, sRGB red ≈ (53.2, 80.1, 67.2).
        assert!((lab([255, 255, 255])[0] - 100.0).abs() < 0.01);
        let r = lab([255, 0, 0]);
        assert!(
            (r[0] - 53.24).abs() < 0.1 && (r[1] - 80.09).abs() < 0.3,
            "{r:?}"
        );
    }

    #[test]
    fn drone_colours_never_resemble_threats_wind_or_each_other() {
        let mut worst = f64::INFINITY;
        for (i, &a) in DRONES.iter().enumerate() {
            for (name, other) in [("threat red", THREAT), ("wind blue", WIND)] {
                let d = worst_delta_e(a, other);
                assert!(d >= MIN_DELTA_E, "drone {i} {a:?} vs {name}: ΔE {d:.1}");
                worst = worst.min(d);
            }
            for (j, &b) in DRONES.iter().enumerate().skip(i + 1) {
                let d = worst_delta_e(a, b);
                assert!(d >= MIN_DELTA_E, "drones {i} and {j}: ΔE {d:.1}");
                worst = worst.min(d);
            }
        }
        assert!(worst_delta_e(THREAT, WIND) >= MIN_DELTA_E);
        assert!(worst_delta_e(THREAT, SAFETY_RING) >= 15.0);
        eprintln!("smallest ΔE*76 (normal, deuteranopia, protanopia): {worst:.1}");
        assert_eq!(drone_color(6), DRONES[1]);
        assert_eq!(css(THREAT), "rgb(200,30,30)");
    }

    #[test]
    fn every_kind_has_its_own_colour() {
        let mut all: Vec<[u8; 3]> = vec![THREAT, SAFETY_RING, WIND, BAND, HARD_LIMIT, INFEASIBLE];
        all.extend(DRONES);
        for (i, a) in all.iter().enumerate() {
            for b in &all[i + 1..] {
                assert_ne!(a, b);
            }
        }
    }
}
