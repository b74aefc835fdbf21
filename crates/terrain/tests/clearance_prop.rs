//! Property test: the max-height pyramid gives the naive clearance (deficit sum bit for bit,
//! minimum AGL exactly whenever it is below the requirement) on random terrains and segments.

use proptest::prelude::*;
use terrain::clearance::{segment_clearance_naive, MaxPyramid, Point3};
use terrain::synthetic::{generate, SyntheticParams};
use terrain::{Dem, LocalPoint};

fn terrain(seed: u64, rows: usize, cols: usize, cell_w: f64, cell_h: f64) -> Dem {
    let p = SyntheticParams {
        seed,
        rows,
        cols,
        cell_m: 1.0,
        ..SyntheticParams::default()
    };
    let d = generate(&p).unwrap();
    Dem::new(rows, cols, cell_w, cell_h, d.heights().to_vec(), None).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]
    #[test]
    fn fast_equals_naive(
        seed in 0u64..1000,
        rows in 8usize..70,
        cols in 8usize..90,
        cell_w in 1.0f64..6.0,
        cell_h in 1.0f64..6.0,
        segs in proptest::collection::vec(
            ((-0.2f64..1.2, -0.2f64..1.2, -0.2f64..1.2, -0.2f64..1.2), (-30.0f64..80.0, -30.0f64..80.0)),
            12),
        required in 0.0f64..40.0,
    ) {
        let dem = terrain(seed, rows, cols, cell_w, cell_h);
        let pyr = MaxPyramid::new(&dem);
        let ext = dem.extent_m();
        let (w, h) = (ext.width_m(), ext.height_m());
        for ((x0, y0, x1, y1), (agl0, agl1)) in segs {
            // Altitudes relative to the ground below each end, so segments graze the terrain.
            let pa = LocalPoint::new(x0 * w, y0 * h);
            let pb = LocalPoint::new(x1 * w, y1 * h);
            let a = Point3::new(pa.x_m, pa.y_m, dem.sample_bilinear(pa).unwrap() + agl0);
            let b = Point3::new(pb.x_m, pb.y_m, dem.sample_bilinear(pb).unwrap() + agl1);
            let naive = segment_clearance_naive(&dem, a, b, required).unwrap();
            let fast = pyr.segment_clearance(&dem, a, b, required).unwrap();
            prop_assert_eq!(fast.samples, naive.samples);
            prop_assert_eq!(fast.deficit_sum_m.to_bits(), naive.deficit_sum_m.to_bits());
            if naive.min_agl_m < required || fast.min_agl_exact {
                prop_assert_eq!(fast.min_agl_m.to_bits(), naive.min_agl_m.to_bits());
            } else {
                prop_assert!(fast.min_agl_m <= naive.min_agl_m);
                prop_assert!(fast.min_agl_m >= required);
            }
        }
    }
}

/// High segments over real-looking terrain are mostly skipped (the point of the pyramid).
#[test]
fn high_segments_evaluate_few_samples() {
    let dem = generate(&SyntheticParams::default()).unwrap();
    let pyr = MaxPyramid::new(&dem);
    let top = dem.stats().max_m;
    let a = Point3::new(10.0, 10.0, top + 50.0);
    let b = Point3::new(990.0, 950.0, top + 60.0);
    let fast = pyr.segment_clearance(&dem, a, b, 10.0).unwrap();
    let naive = segment_clearance_naive(&dem, a, b, 10.0).unwrap();
    assert_eq!(fast.deficit_sum_m, 0.0);
    assert_eq!(naive.deficit_sum_m, 0.0);
    assert_eq!(fast.evaluated, 0);
    assert!(naive.evaluated > 250);
    assert!(fast.min_agl_m >= 10.0 && fast.min_agl_m <= naive.min_agl_m);
}

/// The random segments above are not vacuous: a fixed sample of the same distribution has
/// both deficits and skipped runs, and fast still equals naive on every one.
#[test]
fn segment_mix_has_deficits_and_skips() {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
    let dem = terrain(3, 60, 80, 5.0, 5.0);
    let pyr = MaxPyramid::new(&dem);
    let (w, h) = (dem.extent_m().width_m(), dem.extent_m().height_m());
    let (mut with_deficit, mut with_skips) = (0, 0);
    for _ in 0..300 {
        let pa = LocalPoint::new(rng.random_range(0.0..w), rng.random_range(0.0..h));
        let pb = LocalPoint::new(rng.random_range(0.0..w), rng.random_range(0.0..h));
        let a = Point3::new(
            pa.x_m,
            pa.y_m,
            dem.sample_bilinear(pa).unwrap() + rng.random_range(-30.0..80.0),
        );
        let b = Point3::new(
            pb.x_m,
            pb.y_m,
            dem.sample_bilinear(pb).unwrap() + rng.random_range(-30.0..80.0),
        );
        let naive = segment_clearance_naive(&dem, a, b, 10.0).unwrap();
        let fast = pyr.segment_clearance(&dem, a, b, 10.0).unwrap();
        assert_eq!(fast.deficit_sum_m.to_bits(), naive.deficit_sum_m.to_bits());
        with_deficit += usize::from(naive.deficit_sum_m > 0.0);
        with_skips += usize::from(fast.evaluated < fast.samples);
    }
    assert!(
        with_deficit > 60 && with_skips > 60,
        "{with_deficit} {with_skips}"
    );
}
