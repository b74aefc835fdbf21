//! Property tests: downsampling keeps the extent and never leaves the DEM's height range;
//! contour points lie on the level (linear interpolation along grid edges).

use proptest::prelude::*;
use terrain::Dem;
use viz::contour::contour_segments;
use viz::HeightGrid;

fn dem_strategy() -> impl Strategy<Value = Dem> {
    (2usize..40, 2usize..40, 0.5f64..30.0).prop_flat_map(|(rows, cols, cell)| {
        prop::collection::vec(-50.0f32..900.0, rows * cols)
            .prop_map(move |h| Dem::new(rows, cols, cell, cell, h, None).unwrap())
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn downsampling_keeps_extent_and_range(dem in dem_strategy(), side in 2usize..50) {
        let g = HeightGrid::from_dem(&dem, side);
        prop_assert!(g.rows <= side.max(2) && g.cols <= side.max(2));
        prop_assert!(g.rows <= dem.rows() && g.cols <= dem.cols());
        prop_assert_eq!(g.width_m, dem.extent_m().width_m());
        prop_assert_eq!(g.height_m, dem.extent_m().height_m());
        let lo = dem.heights().iter().fold(f32::MAX, |a, &b| a.min(b)) as f64;
        let hi = dem.heights().iter().fold(f32::MIN, |a, &b| a.max(b)) as f64;
        let (glo, ghi) = g.range_m().unwrap();
        prop_assert!(glo >= lo - 1e-6 && ghi <= hi + 1e-6);
    }

    #[test]
    fn contour_points_interpolate_to_the_level(dem in dem_strategy(), t in 0.05f64..0.95) {
        let g = HeightGrid::from_dem(&dem, 40);
        let (lo, hi) = g.range_m().unwrap();
        let level = lo + t * (hi - lo);
        let (cw, ch) = (g.cell_width_m(), g.cell_height_m());
        for seg in contour_segments(&g, level) {
            for (x, y) in seg {
                // Each point is on a horizontal or vertical edge between two node centres.
                let (fc, fr) = (x / cw - 0.5, (g.height_m - y) / ch - 0.5);
                let on_col = (fc - fc.round()).abs() < 1e-6;
                let on_row = (fr - fr.round()).abs() < 1e-6;
                prop_assert!(on_col || on_row, "({x}, {y}) is not on a grid edge");
                let v = if on_row {
                    let r = fr.round() as usize;
                    let c0 = fc.floor().min((g.cols - 2) as f64) as usize;
                    let f = fc - c0 as f64;
                    g.at(r, c0) + f * (g.at(r, c0 + 1) - g.at(r, c0))
                } else {
                    let c = fc.round() as usize;
                    let r0 = fr.floor().min((g.rows - 2) as f64) as usize;
                    let f = fr - r0 as f64;
                    g.at(r0, c) + f * (g.at(r0 + 1, c) - g.at(r0, c))
                };
                prop_assert!((v - level).abs() < 1e-6 * (1.0 + level.abs()), "value {v} at ({x}, {y}), level {level}");
            }
        }
    }
}
