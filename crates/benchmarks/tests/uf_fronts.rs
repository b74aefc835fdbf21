//! The generated UF reference fronts against `shared/data/pf/UF*.csv`: the
//! same number of rows, and every row equal to 1e-9 (the files carry 10
//! significant digits, so 5e-11 of the difference is their rounding).
//! Plus the documented sizes for requests other than the natural count.

use benchmarks::{Uf, UfId};
use moo::Problem;

fn read_csv(path: &std::path::Path) -> Vec<Vec<f64>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            l.split(',')
                .map(|c| c.trim().parse::<f64>().unwrap())
                .collect()
        })
        .collect()
}

fn check(id: UfId) {
    let path = testkit::require_shared!(&format!("data/pf/{}.csv", id.name()));
    let expected = read_csv(&path);
    let problem = Uf::standard(id);
    let front = problem.reference_front(id.natural_front_size()).unwrap();
    assert_eq!(front.len(), expected.len(), "{}: row count", id.name());
    let mut worst = 0.0_f64;
    for (row, (got, want)) in front.iter().zip(&expected).enumerate() {
        assert_eq!(got.len(), want.len(), "{} row {}", id.name(), row + 1);
        for (k, (g, w)) in got.iter().zip(want).enumerate() {
            let diff = (g - w).abs();
            worst = worst.max(diff);
            assert!(
                diff <= 1e-9,
                "{} row {} column {}: {g} vs file {w}",
                id.name(),
                row + 1,
                k + 1
            );
        }
    }
    eprintln!(
        "{}: {} rows, worst |diff| {worst:e}",
        id.name(),
        front.len()
    );
}

#[test]
fn every_uf_front_matches_its_file_row_for_row() {
    for id in UfId::ALL {
        check(id);
    }
}

#[test]
fn other_request_sizes_follow_the_documented_rule() {
    let two = |id| Uf::standard(id).reference_front(57).unwrap().len();
    for id in [
        UfId::Uf1,
        UfId::Uf2,
        UfId::Uf3,
        UfId::Uf4,
        UfId::Uf6,
        UfId::Uf7,
    ] {
        assert_eq!(two(id), 57, "{}", id.name());
    }
    assert_eq!(two(UfId::Uf5), 21);
    for id in [UfId::Uf8, UfId::Uf9, UfId::Uf10] {
        // ⌊√57⌋ = 7 → 49 points.
        assert_eq!(Uf::standard(id).reference_front(57).unwrap().len(), 49);
    }
    for id in UfId::ALL {
        assert!(Uf::standard(id).reference_front(0).unwrap().is_empty());
    }
}

#[test]
fn fronts_satisfy_their_equations_at_other_sizes() {
    let uf6 = Uf::standard(UfId::Uf6).reference_front(10).unwrap();
    // 3 copies of (0, 1), then 3 on [1/4, 1/2], then 4 on [3/4, 1].
    assert_eq!(&uf6[..3], &[vec![0.0, 1.0], vec![0.0, 1.0], vec![0.0, 1.0]]);
    assert_eq!(uf6[3], vec![0.25, 0.75]);
    assert_eq!(uf6[5], vec![0.5, 0.5]);
    assert_eq!(uf6[6], vec![0.75, 0.25]);
    assert_eq!(uf6[9], vec![1.0, 0.0]);
    for p in Uf::standard(UfId::Uf10).reference_front(400).unwrap() {
        let r2: f64 = p.iter().map(|v| v * v).sum();
        assert!((r2 - 1.0).abs() < 1e-15 && p.iter().all(|&v| v >= 0.0));
    }
    for p in Uf::standard(UfId::Uf9).reference_front(400).unwrap() {
        let sum: f64 = p.iter().sum();
        assert!((sum - 1.0).abs() < 1e-15);
        let spread = 1.0 - p[2];
        assert!(p[0] <= spread / 4.0 + 1e-15 || p[0] >= 0.75 * spread - 1e-15);
    }
}
