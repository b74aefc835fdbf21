//! Seeded synthetic terrain: the built-in default DEM, so firepath runs with no file at all
//! (spec `uav-model.md` §1 "a synthetic generator (seeded, deterministic hills/ridges/valleys
//! with fractal detail)").
//!
//! The landscape is a sum of smooth landforms — a few Gaussian hills, one ridge with a varying
//! crest, one meandering valley — rescaled to `[base, base + relief]`, plus fractal detail
//! (fractional Brownian motion of 2-D gradient noise, Perlin 2002 quintic fade, lattice
//! gradients drawn from ChaCha8). Randomness: a `ChaCha8Rng` keyed by the seed, one stream per
//! component (hills, ridge, valley, one per noise octave), so adding an octave never changes
//! the hills. The crate is independent of `moo`, whose `RngStreams` follow the same scheme.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::dem::Dem;
use crate::error::DemError;
use crate::frames::LatLon;

/// Parameters of [`generate`]. The defaults give about 1 km² (200 × 200 cells of 5 m) of
/// forested hills between roughly 50 and 300 m.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SyntheticParams {
    /// Seed of every random choice.
    pub seed: u64,
    /// Rows (north-south cells).
    pub rows: usize,
    /// Columns (east-west cells).
    pub cols: usize,
    /// Cell size in metres (square cells).
    pub cell_m: f64,
    /// Height of the lowest landform point (m).
    pub base_height_m: f64,
    /// Height span of the landforms above the base (m).
    pub relief_m: f64,
    /// Number of Gaussian hills.
    pub hills: usize,
    /// Add one ridge.
    pub ridge: bool,
    /// Carve one meandering valley.
    pub valley: bool,
    /// Amplitude of the fractal detail (m, of the first octave).
    pub detail_m: f64,
    /// Wavelength of the first noise octave (m).
    pub detail_wavelength_m: f64,
    /// Number of noise octaves (each half the wavelength of the previous one; octaves finer
    /// than a cell are left out).
    pub octaves: u32,
    /// Amplitude ratio between successive octaves.
    pub persistence: f64,
    /// Geographic position of the south-west corner, if the map should be placed on Earth.
    pub origin: Option<LatLon>,
}

impl Default for SyntheticParams {
    fn default() -> Self {
        Self {
            seed: 1,
            rows: 200,
            cols: 200,
            cell_m: 5.0,
            base_height_m: 60.0,
            relief_m: 220.0,
            hills: 5,
            ridge: true,
            valley: true,
            detail_m: 12.0,
            detail_wavelength_m: 250.0,
            octaves: 5,
            persistence: 0.5,
            origin: None,
        }
    }
}

/// Most landform-term and noise-octave evaluations of one [`generate`] call, over all cells:
/// `rows × cols × (hills + octaves + ridge + valley)` ≤ 2²⁸ = 4096² × 16, a few seconds of
/// work in a release build. The default 200 × 200 map needs 480 000; a 4096² map (the
/// scenario limit) may have 16 terms (the defaults have 12), a 1000-hill map about 500² cells.
pub const MAX_TERM_EVALUATIONS: usize = 1 << 28;

/// Per-component stream numbers.
const STREAM_HILLS: u64 = 1;
const STREAM_RIDGE: u64 = 2;
const STREAM_VALLEY: u64 = 3;
const STREAM_NOISE: u64 = 100;

fn stream(seed: u64, n: u64) -> ChaCha8Rng {
    let mut r = ChaCha8Rng::seed_from_u64(seed);
    r.set_stream(n);
    r
}

/// 2-D gradient noise on a square lattice of `spacing_m`, values about in [−1, 1].
struct GradientNoise {
    spacing_m: f64,
    nx: usize,
    grads: Vec<(f64, f64)>,
}

impl GradientNoise {
    fn new(rng: &mut ChaCha8Rng, spacing_m: f64, width_m: f64, height_m: f64) -> Self {
        let nx = (width_m / spacing_m).ceil() as usize + 2;
        let ny = (height_m / spacing_m).ceil() as usize + 2;
        let grads = (0..nx * ny)
            .map(|_| {
                let a = rng.random_range(0.0..std::f64::consts::TAU);
                (a.cos(), a.sin())
            })
            .collect();
        Self {
            spacing_m,
            nx,
            grads,
        }
    }

    fn at(&self, x_m: f64, y_m: f64) -> f64 {
        let u = x_m / self.spacing_m;
        let v = y_m / self.spacing_m;
        let (i, j) = (u.floor() as usize, v.floor() as usize);
        let (fu, fv) = (u - i as f64, v - j as f64);
        let dot = |di: usize, dj: usize| {
            let (gx, gy) = self.grads[(j + dj) * self.nx + i + di];
            gx * (fu - di as f64) + gy * (fv - dj as f64)
        };
        let fade = |t: f64| t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
        let (a, b) = (fade(fu), fade(fv));
        let bottom = dot(0, 0) + a * (dot(1, 0) - dot(0, 0));
        let top = dot(0, 1) + a * (dot(1, 1) - dot(0, 1));
        // The raw range of 2-D Perlin noise is ±√½; scale to about ±1.
        std::f64::consts::SQRT_2 * (bottom + b * (top - bottom))
    }
}

/// Generates a DEM (row 0 north) from `p`; same parameters → bit-identical heights.
///
/// ```
/// use terrain::synthetic::{generate, SyntheticParams};
/// let p = SyntheticParams { rows: 40, cols: 50, ..SyntheticParams::default() };
/// let a = generate(&p).unwrap();
/// assert_eq!(a.heights(), generate(&p).unwrap().heights());
/// assert_eq!((a.rows(), a.cols(), a.cell_width_m()), (40, 50, 5.0));
/// ```
pub fn generate(p: &SyntheticParams) -> Result<Dem, DemError> {
    generate_with_limit(p, MAX_TERM_EVALUATIONS)
}

/// [`generate`] with another bound on the work than [`MAX_TERM_EVALUATIONS`] (the CLI's limit
/// `synthetic_work`).
pub fn generate_with_limit(
    p: &SyntheticParams,
    max_term_evaluations: usize,
) -> Result<Dem, DemError> {
    if p.rows == 0 || p.cols == 0 || p.rows.saturating_mul(p.cols) > 100_000_000 {
        return Err(DemError::invalid(
            "synthetic terrain size",
            format!("{} x {}", p.cols, p.rows),
            "1 to 100 000 000 cells",
        ));
    }
    for (what, v) in [
        ("cell_m", p.cell_m),
        ("detail_wavelength_m", p.detail_wavelength_m),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(DemError::invalid(
                format!("synthetic {what}"),
                v,
                "a finite positive number",
            ));
        }
    }
    for (what, v) in [
        ("base_height_m", p.base_height_m),
        ("relief_m", p.relief_m),
        ("detail_m", p.detail_m),
        ("persistence", p.persistence),
    ] {
        if !v.is_finite() || (what != "base_height_m" && v < 0.0) {
            return Err(DemError::invalid(
                format!("synthetic {what}"),
                v,
                "a finite non-negative number",
            ));
        }
    }
    if p.octaves > 12 {
        return Err(DemError::invalid(
            "synthetic octaves",
            p.octaves,
            "at most 12",
        ));
    }
    // The hill list is allocated up front: an absurd count must be an error, not an abort.
    if p.hills > 1000 {
        return Err(DemError::invalid(
            "synthetic hills",
            p.hills,
            "at most 1000",
        ));
    }
    // Every landform term (hill, ridge, valley) and every noise octave is evaluated at every
    // cell: bound the product, not only each factor (4096² cells with 1000 hills took minutes).
    let terms = p.hills + p.octaves as usize + usize::from(p.ridge) + usize::from(p.valley);
    let cells = p.rows * p.cols;
    if cells.saturating_mul(terms) > max_term_evaluations {
        return Err(DemError::invalid(
            "synthetic terrain work rows x cols x (hills + octaves + ridge + valley)",
            format!(
                "{} x {} x ({} + {} + {} + {}) = {}",
                p.rows,
                p.cols,
                p.hills,
                p.octaves,
                u8::from(p.ridge),
                u8::from(p.valley),
                cells.saturating_mul(terms)
            ),
            format!(
                "at most {max_term_evaluations} (fewer cells, hills or octaves; or raise the \
                 limit `synthetic_work`, firepath: `--limit synthetic_work=N`)"
            ),
        ));
    }
    let w = p.cols as f64 * p.cell_m;
    let h = p.rows as f64 * p.cell_m;
    if !(w.is_finite() && h.is_finite()) {
        return Err(DemError::invalid(
            "synthetic map size cols x cell_m, rows x cell_m (m)",
            format!("{w} x {h}"),
            "finite sizes (a smaller cell_m)",
        ));
    }
    // A noise lattice gets one node per `spacing`: finer than a cell it adds nothing the grid
    // can show, and its gradient table would outgrow the raster (detail_wavelength_m = 0.01
    // asked for 6.4 GB on a 10 x 10 map). A first octave finer than a cell is refused; later
    // octaves that halve below a cell are left out (they could only alias), so the lattices
    // of all octaves used hold at most about 4/3 × (rows + 3) × (cols + 3) nodes.
    if p.octaves > 0 && p.detail_m != 0.0 && p.detail_wavelength_m < p.cell_m {
        return Err(DemError::invalid(
            "synthetic detail_wavelength_m (m)",
            p.detail_wavelength_m,
            format!(
                "at least one cell, cell_m = {} (a longer wavelength, or detail_m = 0)",
                p.cell_m
            ),
        ));
    }
    let size = w.max(h);

    // Landforms.
    let mut rng = stream(p.seed, STREAM_HILLS);
    let hills: Vec<(f64, f64, f64, f64)> = (0..p.hills)
        .map(|_| {
            let cx = rng.random_range(0.1..0.9) * w;
            let cy = rng.random_range(0.1..0.9) * h;
            let sigma = rng.random_range(0.08..0.22) * size;
            let amp = rng.random_range(0.35..1.0);
            (cx, cy, sigma, amp)
        })
        .collect();
    let mut rng = stream(p.seed, STREAM_RIDGE);
    let ridge = p.ridge.then(|| {
        let (cx, cy) = (
            rng.random_range(0.3..0.7) * w,
            rng.random_range(0.3..0.7) * h,
        );
        let ang: f64 = rng.random_range(0.0..std::f64::consts::PI);
        let width = rng.random_range(0.05..0.1) * size;
        let amp = rng.random_range(0.5..0.9);
        let phase = rng.random_range(0.0..std::f64::consts::TAU);
        (cx, cy, ang.cos(), ang.sin(), width, amp, phase)
    });
    let mut rng = stream(p.seed, STREAM_VALLEY);
    let valley = p.valley.then(|| {
        let (cx, cy) = (
            rng.random_range(0.25..0.75) * w,
            rng.random_range(0.25..0.75) * h,
        );
        let ang: f64 = rng.random_range(0.0..std::f64::consts::PI);
        let width = rng.random_range(0.04..0.08) * size;
        let depth = rng.random_range(0.3..0.6);
        let meander = rng.random_range(0.05..0.12) * size;
        let wavelength = rng.random_range(0.4..0.8) * size;
        (
            cx,
            cy,
            ang.cos(),
            ang.sin(),
            width,
            depth,
            meander,
            wavelength,
        )
    });
    let landform = |x: f64, y: f64| -> f64 {
        let mut z = 0.0;
        for &(cx, cy, s, a) in &hills {
            let d2 = (x - cx).powi(2) + (y - cy).powi(2);
            z += a * (-d2 / (2.0 * s * s)).exp();
        }
        if let Some((cx, cy, ux, uy, width, amp, phase)) = ridge {
            let along = (x - cx) * ux + (y - cy) * uy;
            let across = -(x - cx) * uy + (y - cy) * ux;
            let crest = 0.7 + 0.3 * (along / size * 9.0 + phase).sin();
            let fade = (-(along / (0.6 * size)).powi(2)).exp();
            z += amp * crest * fade * (-(across * across) / (2.0 * width * width)).exp();
        }
        if let Some((cx, cy, ux, uy, width, depth, meander, wl)) = valley {
            let along = (x - cx) * ux + (y - cy) * uy;
            let across = -(x - cx) * uy + (y - cy) * ux;
            let d = across - meander * (std::f64::consts::TAU * along / wl).sin();
            z -= depth * (-(d * d) / (2.0 * width * width)).exp();
        }
        z
    };
    let mut shape = Vec::with_capacity(p.rows * p.cols);
    for r in 0..p.rows {
        let y = (p.rows as f64 - r as f64 - 0.5) * p.cell_m;
        for c in 0..p.cols {
            let x = (c as f64 + 0.5) * p.cell_m;
            shape.push(landform(x, y));
        }
    }
    let (lo, hi) = shape
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let span = if hi > lo { hi - lo } else { 1.0 };

    // Fractal detail.
    let octaves: Vec<(GradientNoise, f64)> = (0..p.octaves)
        .take_while(|&k| p.detail_wavelength_m / f64::from(1u32 << k) >= p.cell_m)
        .map(|k| {
            let mut rng = stream(p.seed, STREAM_NOISE + u64::from(k));
            let spacing = p.detail_wavelength_m / f64::from(1u32 << k);
            (
                GradientNoise::new(&mut rng, spacing, w, h),
                p.detail_m * p.persistence.powi(k as i32),
            )
        })
        .collect();
    let mut heights = Vec::with_capacity(p.rows * p.cols);
    for r in 0..p.rows {
        let y = (p.rows as f64 - r as f64 - 0.5) * p.cell_m;
        for c in 0..p.cols {
            let x = (c as f64 + 0.5) * p.cell_m;
            let mut z = p.base_height_m + p.relief_m * (shape[r * p.cols + c] - lo) / span;
            for (noise, amp) in &octaves {
                z += amp * noise.at(x, y);
            }
            heights.push(z as f32);
        }
    }
    let dem = Dem::new(p.rows, p.cols, p.cell_m, p.cell_m, heights, None)?;
    Ok(match p.origin {
        Some(o) => dem.with_local_origin(o),
        None => dem,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{LocalPoint, RasterCell};

    #[test]
    fn same_seed_same_heights_other_seed_differs() {
        let p = SyntheticParams::default();
        let a = generate(&p).unwrap();
        let b = generate(&p).unwrap();
        assert_eq!(a.heights(), b.heights());
        let c = generate(&SyntheticParams {
            seed: 2,
            ..p.clone()
        })
        .unwrap();
        let differing = a
            .heights()
            .iter()
            .zip(c.heights())
            .filter(|(x, y)| x != y)
            .count();
        assert!(differing > a.heights().len() * 9 / 10, "{differing}");
        // Octaves use their own streams: removing one leaves the landforms unchanged.
        let fewer = generate(&SyntheticParams {
            octaves: 4,
            ..p.clone()
        })
        .unwrap();
        let max_diff = a
            .heights()
            .iter()
            .zip(fewer.heights())
            .map(|(x, y)| (x - y).abs())
            .fold(0.0f32, f32::max);
        // The 5th octave has amplitude 12·0.5⁴ = 0.75 m.
        assert!(max_diff > 0.0 && max_diff < 1.1, "{max_diff}");
    }

    #[test]
    fn looks_like_hills_not_noise() {
        for seed in [1, 7, 42, 1234] {
            let dem = generate(&SyntheticParams {
                seed,
                ..SyntheticParams::default()
            })
            .unwrap();
            let s = dem.stats();
            assert!(s.min_m > 30.0 && s.max_m < 320.0, "seed {seed}: {s:?}");
            assert!(s.max_m - s.min_m > 150.0, "seed {seed}: {s:?}");
            // Smooth: neighbouring cells differ by a small fraction of the relief on average
            // (white noise of this range would differ by ~80 m).
            let (rows, cols) = (dem.rows(), dem.cols());
            let h = dem.heights();
            let mut sum = 0.0f64;
            let mut n = 0usize;
            for r in 0..rows {
                for c in 1..cols {
                    sum += f64::from((h[r * cols + c] - h[r * cols + c - 1]).abs());
                    n += 1;
                }
            }
            let mean_step = sum / n as f64;
            assert!(
                mean_step < 4.0 && mean_step > 0.2,
                "seed {seed}: mean step {mean_step} m"
            );
        }
    }

    #[test]
    fn origin_places_the_map() {
        let o = LatLon::new(-35.3, 149.1);
        let p = SyntheticParams {
            origin: Some(o),
            rows: 20,
            cols: 30,
            ..SyntheticParams::default()
        };
        let dem = generate(&p).unwrap();
        let sw = dem.to_wgs84(LocalPoint::new(0.0, 0.0)).unwrap();
        assert!((sw.lat_deg - o.lat_deg).abs() < 1e-12 && (sw.lon_deg - o.lon_deg).abs() < 1e-12);
        let ne = dem.to_wgs84(dem.extent_m().max).unwrap();
        // 100 m north ≈ 0.000 9°; 150 m east at 35.3°S ≈ 0.001 65°.
        assert!(
            (ne.lat_deg - o.lat_deg - 100.0 / 110_950.0).abs() < 2e-6,
            "{ne:?}"
        );
        assert!(
            (ne.lon_deg - o.lon_deg - 150.0 / 90_950.0).abs() < 2e-6,
            "{ne:?}"
        );
        assert!(dem.height_at(RasterCell::new(0, 0)).is_some());
    }

    #[test]
    fn bad_parameters_are_errors() {
        let d = SyntheticParams::default();
        assert!(generate(&SyntheticParams {
            rows: 0,
            ..d.clone()
        })
        .is_err());
        assert!(generate(&SyntheticParams {
            cell_m: 0.0,
            ..d.clone()
        })
        .is_err());
        assert!(generate(&SyntheticParams {
            relief_m: f64::NAN,
            ..d.clone()
        })
        .is_err());
        assert!(generate(&SyntheticParams {
            octaves: 40,
            ..d.clone()
        })
        .is_err());
    }

    #[test]
    fn work_lattice_and_extent_are_bounded() {
        let d = SyntheticParams::default();
        let msg = |p: SyntheticParams| generate(&p).unwrap_err().to_string();
        // Found by fuzzing the scenario reader: each refused before any allocation or loop.
        let e = msg(SyntheticParams {
            rows: 4096,
            cols: 4096,
            hills: 1000,
            ..d.clone()
        });
        assert!(
            e.contains("rows x cols x (hills + octaves + ridge + valley)")
                && e.contains("4096 x 4096 x (1000 + 5 + 1 + 1)")
                && e.contains(&format!("at most {MAX_TERM_EVALUATIONS}")),
            "{e}"
        );
        let e = msg(SyntheticParams {
            detail_wavelength_m: 1e-300,
            ..d.clone()
        });
        assert!(
            e.contains("detail_wavelength_m") && e.contains("cell_m = 5"),
            "{e}"
        );
        let e = msg(SyntheticParams {
            cell_m: 1e308,
            ..d.clone()
        });
        assert!(e.contains("cols x cell_m") && e.contains("inf"), "{e}");
        // The limits admit the scenario-sized default map and the finest sensible detail.
        let p = SyntheticParams {
            rows: 4,
            cols: 3,
            detail_wavelength_m: 5.0 * 16.0,
            ..d.clone()
        };
        assert_eq!(generate(&p).unwrap().heights().len(), 12);
        let terms = d.hills + d.octaves as usize + 2;
        assert!(4096 * 4096 * terms <= MAX_TERM_EVALUATIONS);
    }

    #[test]
    fn octaves_finer_than_a_cell_are_left_out() {
        // 50 m cells: octaves of 250, 125 and 62.5 m are drawn, 31.25 and 15.6 m are not.
        let coarse = |octaves| SyntheticParams {
            rows: 30,
            cols: 40,
            cell_m: 50.0,
            octaves,
            ..SyntheticParams::default()
        };
        let five = generate(&coarse(5)).unwrap();
        let three = generate(&coarse(3)).unwrap();
        let two = generate(&coarse(2)).unwrap();
        assert_eq!(five.heights(), three.heights());
        assert_ne!(three.heights(), two.heights());
    }
}
