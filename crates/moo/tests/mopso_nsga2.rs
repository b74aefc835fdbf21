//! MOPSO, NSGA-II and their building blocks: the hypercube grid, Coello and
//! polynomial mutation, SBX. Every test checks behaviour that a wrong
//! implementation would break.

use moo::algorithms::grid::{Grid, GridRule};
use moo::rng::{Purpose, RngStreams};

// ---------------------------------------------------------------- grid ----

#[test]
fn grid_floor_rule_on_hand_made_points() {
    // f1 in [0, 3], f2 in [10, 10] (zero width); ndiv = 3 → w1 = 1.
    let pts = [
        [0.0, 10.0],   // min edge → 0
        [0.999, 10.0], // just below the first interior edge → 0
        [1.0, 10.0],   // on the first interior edge → 1 (cells are [lo, lo + w))
        [2.5, 10.0],   // → 2
        [3.0, 10.0],   // on the max edge → clamped to ndiv − 1 = 2
    ];
    let g = Grid::build(&pts, 3, GridRule::Floor).unwrap();
    let cells: Vec<&[usize]> = (0..pts.len()).map(|i| g.cell_of(i)).collect();
    assert_eq!(cells, vec![&[0, 0][..], &[0, 0], &[1, 0], &[2, 0], &[2, 0]]);
    assert_eq!(g.lower(), &[0.0, 10.0]);
    assert_eq!(g.upper(), &[3.0, 10.0]);
    assert_eq!(g.occupied_cells(), 3);
    assert_eq!(g.crowding_of(0), 2);
    assert_eq!(g.crowding_of(2), 1);
    assert_eq!(g.crowding_of(4), 2);
}

#[test]
fn grid_linspace_edge_rule_on_hand_made_points() {
    // edges of f1: 0, 1, 2, 3. A point on an interior edge belongs to the
    // lower cell (first edge with f ≤ edge, minus one).
    let pts = [
        [0.0, 5.0],
        [0.999, 5.0],
        [1.0, 5.0], // on edge 1 → cell 0 (Floor would say 1)
        [1.001, 5.0],
        [2.5, 5.0],
        [3.0, 5.0], // max edge → last cell
    ];
    let g = Grid::build(&pts, 3, GridRule::LinspaceEdges).unwrap();
    let f1: Vec<usize> = (0..pts.len()).map(|i| g.cell_of(i)[0]).collect();
    assert_eq!(f1, vec![0, 0, 0, 1, 2, 2]);
    // zero-width objective: everyone in cell 0
    assert!((0..pts.len()).all(|i| g.cell_of(i)[1] == 0));
    let floor = Grid::build(&pts, 3, GridRule::Floor).unwrap();
    assert_eq!(floor.cell_of(2)[0], 1);
}

#[test]
fn grid_never_allocates_ndiv_to_the_m() {
    // 5 objectives × 1000 divisions would be 10^15 dense cells.
    let pts: Vec<Vec<f64>> = (0..50)
        .map(|i| (0..5).map(|m| ((i * (m + 3)) % 17) as f64).collect())
        .collect();
    let g = Grid::build(&pts, 1000, GridRule::Floor).unwrap();
    assert!(g.cells().len() <= pts.len());
    for i in 0..pts.len() {
        assert!(g.cell_of(i).iter().all(|&c| c < 1000));
    }
}

/// 1 + 2 + 4 members in three separate cells → P(cell) ∝ 1, 1/2, 1/4, i.e.
/// 4/7, 2/7, 1/7; inside a cell members are uniform.
#[test]
fn leader_roulette_frequencies_are_inverse_to_cell_counts() {
    let pts = [
        [0.0, 3.0], // cell A (alone)
        [1.5, 1.5], // cell B
        [1.6, 1.4], // cell B
        [3.0, 0.0], // cell C
        [2.9, 0.1],
        [2.95, 0.05],
        [2.8, 0.2],
    ];
    let g = Grid::build(&pts, 3, GridRule::Floor).unwrap();
    assert_eq!(g.occupied_cells(), 3);
    let mut rng = RngStreams::new(2024).population(1, Purpose::Leader);
    let draws = 70_000;
    let mut counts = [0usize; 7];
    for _ in 0..draws {
        counts[g.select_leader(&mut rng).unwrap()] += 1;
    }
    let freq = |idx: &[usize]| idx.iter().map(|&i| counts[i]).sum::<usize>() as f64 / draws as f64;
    let tol = 0.01; // ≈ 5σ for p = 4/7 at 70k draws
    assert!((freq(&[0]) - 4.0 / 7.0).abs() < tol, "{counts:?}");
    assert!((freq(&[1, 2]) - 2.0 / 7.0).abs() < tol, "{counts:?}");
    assert!((freq(&[3, 4, 5, 6]) - 1.0 / 7.0).abs() < tol, "{counts:?}");
    // uniform inside cell C: each ≈ 1/28
    for i in 3..7 {
        let f = counts[i] as f64 / draws as f64;
        assert!((f - 1.0 / 28.0).abs() < 0.005, "{counts:?}");
    }
}

#[test]
fn deletion_takes_only_from_the_most_crowded_cell() {
    let pts = [
        [0.0, 3.0],
        [1.5, 1.5],
        [1.6, 1.4],
        [3.0, 0.0],
        [2.9, 0.1],
        [2.95, 0.05],
    ];
    let g = Grid::build(&pts, 3, GridRule::Floor).unwrap();
    let mut rng = RngStreams::new(7).population(1, Purpose::Archive);
    let mut seen = [0usize; 6];
    for _ in 0..3000 {
        let v = g.most_crowded_member(&mut rng).unwrap();
        assert!(
            (3..6).contains(&v),
            "victim {v} is not in the most crowded cell"
        );
        seen[v] += 1;
    }
    // every member of the crowded cell gets deleted sometimes (uniform)
    assert!(seen[3..].iter().all(|&c| c > 800), "{seen:?}");

    // pruning to 3: first from C (3 → 2), then C and B tie at 2 …
    let mut g = g;
    let removed = g.prune_most_crowded(3, &mut rng);
    assert_eq!(removed.len(), 3);
    assert_eq!(g.live(), 3);
    // the singleton cell A is never touched while others hold 2 or more
    assert!(!removed.contains(&0));
    // after pruning every occupied cell has exactly one member
    assert!(g.cells().iter().all(|c| c.members.len() <= 1));
    assert_eq!(g.occupied_cells(), 3);
    // pruned points are gone from the roulette
    for _ in 0..500 {
        let l = g.select_leader(&mut rng).unwrap();
        assert!(!removed.contains(&l));
    }
}
