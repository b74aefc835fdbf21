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
fn grid_inflation_widens_the_box_and_moves_extremes_inwards() {
    let pts = [[0.0, 0.0], [0.15, 0.55], [1.0, 1.0]];
    let plain = Grid::build(&pts, 6, GridRule::Floor).unwrap();
    let wide = Grid::build_inflated(&pts, 6, GridRule::Floor, 0.1).unwrap();
    assert_eq!(wide.lower(), &[-0.1, -0.1]);
    assert_eq!(wide.upper(), &[1.1, 1.1]);
    // w = 0.2: 0 → 0, 0.15 → 1, 1 → 5 (inside, not clamped)
    assert_eq!(plain.cell_of(1)[0], 0);
    assert_eq!(wide.cell_of(1)[0], 1);
    assert_eq!(wide.cell_of(2), &[5, 5]);
    assert_eq!(wide.cell_of(1)[1], 3);
    assert!(Grid::build_inflated(&pts, 6, GridRule::Floor, -0.1).is_err());
    assert!(Grid::build_inflated(&pts, 6, GridRule::Floor, f64::NAN).is_err());
    // zero inflation is the plain grid
    let zero = Grid::build_inflated(&pts, 6, GridRule::LinspaceEdges, 0.0).unwrap();
    let lin = Grid::build(&pts, 6, GridRule::LinspaceEdges).unwrap();
    assert!((0..3).all(|i| zero.cell_of(i) == lin.cell_of(i)));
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

// ----------------------------------------------------------- operators ----

use moo::algorithm::{Algorithm, Context, Step};
use moo::algorithms::mopso::{clamp_and_reverse, Mopso, MopsoParams};
use moo::algorithms::nsga2::{survival, Nsga2, Nsga2Params};
use moo::algorithms::operators::mutation::{
    coello_mutation, mojs_mutation_probability, mopso_mutation_probability, polynomial_mutation,
};
use moo::algorithms::operators::sbx::sbx;
use moo::dominance::{compare, Dominance};
use moo::executor::evaluate_batch;
use moo::testing::{BinhKorn, Schaffer2};
use moo::{Bounds, Evaluation, Executor, MooError, Problem, RunResult, Solution, Termination};
use rand::Rng;

#[test]
fn coello_mutation_changes_exactly_one_coordinate_inside_the_box() {
    let b = Bounds::new(
        vec![-1.0, 0.0, 10.0, -5.0, 0.0],
        vec![1.0, 2.0, 20.0, 5.0, 1e-3],
    )
    .unwrap();
    let mut hits = [0usize; 5];
    for k in 0..2000u64 {
        let mut init = RngStreams::new(k).stream(0, 0, Purpose::Init);
        let x0: Vec<f64> = (0..5)
            .map(|d| init.random_range(b.lower()[d]..b.upper()[d]))
            .collect();
        let mut x = x0.clone();
        let mut rng = RngStreams::new(k).stream(1, 0, Purpose::Mutation);
        let p = 0.3;
        let d = coello_mutation(&mut x, &b, 1.0 + 1e-9, &mut rng).unwrap();
        hits[d] += 1;
        assert!(b.contains(&x), "{x:?}");
        let changed: Vec<usize> = (0..5).filter(|&j| x[j] != x0[j]).collect();
        assert_eq!(changed, vec![d]);
        // with p < 1 the window is p·Δ_d around x_d
        let mut y = x0.clone();
        if let Some(d) = coello_mutation(&mut y, &b, p, &mut rng) {
            assert!((y[d] - x0[d]).abs() <= p * b.width(d) + 1e-12);
            assert!(b.contains(&y));
        } else {
            assert_eq!(y, x0);
        }
    }
    // the coordinate is uniform
    assert!(hits.iter().all(|&h| h > 300), "{hits:?}");
}

#[test]
fn mutation_probability_schedules() {
    let t_max = 200;
    assert_eq!(mopso_mutation_probability(0, t_max, 0.5), 1.0);
    assert_eq!(mopso_mutation_probability(t_max, t_max, 0.5), 0.0);
    let series: Vec<f64> = (0..t_max)
        .map(|t| mopso_mutation_probability(t, t_max, 0.5))
        .collect();
    assert!(series.windows(2).all(|w| w[1] < w[0]));
    // exponent 5/r_mut = 10 at r_mut = 0.5
    let p = mopso_mutation_probability(t_max / 10, t_max, 0.5);
    assert!((p - 0.9f64.powi(10)).abs() < 1e-12);
    assert_eq!(mojs_mutation_probability(1, t_max, 0.15), 1.0);
    assert_eq!(mojs_mutation_probability(t_max, t_max, 0.15), 0.0);
}

#[test]
fn polynomial_mutation_respects_bounds_and_probability() {
    let b = Bounds::uniform(10, 0.0, 1.0).unwrap();
    let mut moved = 0usize;
    for k in 0..500u64 {
        let mut rng = RngStreams::new(k).stream(1, 0, Purpose::Mutation);
        // start on the bounds and near them: the child stays inside
        let mut x = vec![0.0, 1.0, 1e-9, 1.0 - 1e-9, 0.5, 0.25, 0.75, 0.0, 1.0, 0.5];
        let x0 = x.clone();
        let n = polynomial_mutation(&mut x, &b, 20.0, 1.0, &mut rng);
        assert_eq!(n, 10);
        assert!(b.contains(&x), "{x:?}");
        // Interior variables always move. On a bound, the bounded form only
        // moves inwards (half of the draws give δ_q = 0 there).
        moved += [2, 3, 4, 5, 6, 9]
            .iter()
            .filter(|&&d| x[d] != x0[d])
            .count();
        // η = 20 keeps steps small: typical |δ| well under 0.3 of the range
        assert!((0..10).all(|d| (x[d] - x0[d]).abs() < 0.5));
        let mut y = x0.clone();
        assert_eq!(polynomial_mutation(&mut y, &b, 20.0, 0.0, &mut rng), 0);
        assert_eq!(y, x0);
    }
    assert!(moved > 2950, "{moved}");
}

#[test]
fn sbx_children_are_in_bounds_spread_symmetrically_and_copy_identical_parents() {
    let b = Bounds::uniform(4, -1.0, 1.0).unwrap();
    let wide = Bounds::uniform(1, -1e6, 1e6).unwrap();
    let mut expanding = 0usize;
    let mut first_is_upper = 0usize;
    let trials = 4000u64;
    for k in 0..trials {
        let mut rng = RngStreams::new(k).stream(1, 0, Purpose::Crossover);
        let p1 = [-1.0, 0.99, 0.3, -0.2];
        let p2 = [-0.9, 1.0, -0.3, 0.6];
        let (c1, c2) = sbx(&p1, &p2, &b, 15.0, 1.0, &mut rng);
        assert!(b.contains(&c1) && b.contains(&c2), "{c1:?} {c2:?}");
        // identical parents give identical children (equal to them)
        let (d1, d2) = sbx(&p1, &p1, &b, 15.0, 1.0, &mut rng);
        assert_eq!(d1, p1.to_vec());
        assert_eq!(d2, p1.to_vec());
        // far from the bounds the two children are mirror images about the
        // parents' mean, and contracting/expanding are equally likely
        let (e1, e2) = sbx(&[0.0], &[1.0], &wide, 15.0, 1.0, &mut rng);
        assert!(((e1[0] + e2[0]) - 1.0).abs() < 1e-9, "{e1:?} {e2:?}");
        if (e1[0] - e2[0]).abs() > 1.0 {
            expanding += 1;
        }
        if e1[0] > e2[0] {
            first_is_upper += 1;
        }
    }
    let frac = expanding as f64 / trials as f64;
    assert!((frac - 0.5).abs() < 0.05, "{frac}");
    let frac = first_is_upper as f64 / trials as f64;
    assert!((frac - 0.5).abs() < 0.05, "{frac}");
    // per-variable probability 0 copies the parents
    let mut rng = RngStreams::new(1).stream(1, 0, Purpose::Crossover);
    let (c1, c2) = sbx(
        &[0.1, 0.2],
        &[0.5, 0.6],
        &Bounds::uniform(2, 0.0, 1.0).unwrap(),
        15.0,
        0.0,
        &mut rng,
    );
    assert_eq!((c1, c2), (vec![0.1, 0.2], vec![0.5, 0.6]));
}

// --------------------------------------------------------- algorithms -----

/// Drives an algorithm by hand so invariants can be checked after every
/// batch; `check` sees (algorithm, batch asked, evaluated batch, population
/// before the tell).
fn drive<A: Algorithm>(
    problem: &dyn Problem,
    alg: &mut A,
    seed: u64,
    iterations: usize,
    mut check: impl FnMut(&A, &[Vec<f64>], &[Solution], &[Solution]),
) {
    let mut ctx = Context::new(problem, RngStreams::new(seed), iterations);
    alg.validate(problem).unwrap();
    while !ctx.initialized {
        let batch = alg.ask(&ctx);
        let evaluated = evaluate_batch(problem, batch).unwrap();
        let step = alg.tell(&ctx, evaluated);
        ctx.advance(step);
    }
    for _ in 0..iterations {
        let before = alg.population().to_vec();
        let batch = alg.ask(&ctx);
        let evaluated = evaluate_batch(problem, batch.clone()).unwrap();
        let step = alg.tell(&ctx, evaluated.clone());
        assert_eq!(step, Step::Complete, "one batch is one iteration");
        ctx.advance(step);
        check(alg, &batch, &evaluated, &before);
    }
    assert_eq!(ctx.iteration, iterations);
}

/// f1 = x0 + Σ_{d>0} x_d, f2 = 1 − x0 + Σ_{d>0} x_d on [0, 1]^D: every
/// x_d (d > 0) is pushed against its lower bound.
struct LowerCorner {
    bounds: Bounds,
}
impl Problem for LowerCorner {
    fn name(&self) -> &str {
        "lower-corner"
    }
    fn n_obj(&self) -> usize {
        2
    }
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn evaluate(&self, x: &[f64], out: &mut Evaluation) {
        let rest: f64 = x[1..].iter().sum();
        out.objectives[0] = x[0] + rest;
        out.objectives[1] = 1.0 - x[0] + rest;
    }
}

#[test]
fn clamp_and_reverse_reflects_only_escaped_components() {
    let b = Bounds::new(vec![0.0, -1.0, 2.0], vec![1.0, 1.0, 2.0]).unwrap();
    let mut x = vec![-0.5, 0.3, 2.5];
    let mut v = vec![-0.7, 0.2, 0.5];
    assert_eq!(clamp_and_reverse(&mut x, &mut v, &b), 2);
    assert_eq!(x, vec![0.0, 0.3, 2.0]);
    assert_eq!(v, vec![0.7, 0.2, -0.5]);
}

#[test]
fn mopso_reverses_velocity_when_a_particle_hits_the_boundary() {
    let problem = LowerCorner {
        bounds: Bounds::uniform(6, 0.0, 1.0).unwrap(),
    };
    let params = MopsoParams {
        swarm_size: 30,
        repository_size: 30,
        ..MopsoParams::default()
    };
    let mut alg = Mopso::new(params);
    let mut hits = 0usize;
    drive(&problem, &mut alg, 11, 30, |alg, batch, _, before| {
        for (i, x) in batch.iter().enumerate() {
            assert!(problem.bounds().contains(x));
            for (d, &xd) in x.iter().enumerate() {
                let old = before[i].x[d];
                let v = alg.velocities()[i][d];
                if xd == 0.0 && old > 0.0 {
                    hits += 1;
                    assert!(
                        v >= 0.0,
                        "particle {i} hit the lower bound of {d} but v = {v}"
                    );
                }
                if xd == 1.0 && old < 1.0 {
                    hits += 1;
                    assert!(
                        v <= 0.0,
                        "particle {i} hit the upper bound of {d} but v = {v}"
                    );
                }
            }
        }
    });
    assert!(
        hits > 50,
        "only {hits} boundary hits: the test exercises nothing"
    );
}

/// No member dominates another; `allow_equal` admits exact duplicates
/// (NSGA-II's population may hold copies, MOPSO's repository may not).
fn assert_mutually_nondominated(set: &[Solution], allow_equal: bool) {
    for (i, a) in set.iter().enumerate() {
        for (j, b) in set.iter().enumerate() {
            if i != j {
                let d = compare(a, b);
                assert!(
                    d == Dominance::NonDominated || (allow_equal && d == Dominance::Equal),
                    "members {i} and {j} are {d:?}: {:?} vs {:?}",
                    a.objectives,
                    b.objectives
                );
            }
        }
    }
}

#[test]
fn mopso_repository_respects_capacity_and_holds_no_dominated_member() {
    let problem = Schaffer2::new(3);
    let params = MopsoParams {
        swarm_size: 40,
        repository_size: 15,
        ..MopsoParams::default()
    };
    let mut alg = Mopso::new(params);
    let mut saw_full = false;
    drive(&problem, &mut alg, 5, 40, |alg, _, evaluated, _| {
        let rep = alg.repository();
        assert!(rep.len() <= 15, "repository holds {}", rep.len());
        saw_full |= rep.len() == 15;
        assert_mutually_nondominated(rep, false);
        // nothing evaluated this iteration dominates a repository member
        for e in evaluated {
            assert!(rep.iter().all(|r| compare(e, r) != Dominance::Dominates));
        }
        // pbest is never dominated by the particle's current position
        for (p, s) in alg.personal_bests().iter().zip(evaluated) {
            assert_ne!(compare(s, p), Dominance::Dominates);
        }
    });
    assert!(
        saw_full,
        "the capacity was never reached: the test exercises nothing"
    );
}

#[test]
fn nsga2_survival_keeps_whole_better_fronts() {
    // front 0: 3 points, front 1: 2 points, front 2: 4 points
    let pts = [
        [5.0, 5.0], // front 2, extreme
        [0.0, 2.0], // front 0
        [1.0, 1.0], // front 0
        [2.0, 0.0], // front 0
        [1.5, 3.0], // front 1
        [3.0, 1.5], // front 1
        [4.0, 6.0], // front 2, extreme
        [4.6, 5.4], // front 2, crowded interior
        [4.4, 5.6], // front 2, crowded interior
    ];
    let s = survival(&pts, None, 7);
    let kept: Vec<usize> = s.iter().map(|t| t.0).collect();
    assert_eq!(&kept[..5], &[1, 2, 3, 4, 5]);
    // the two extremes of the last front (infinite crowding) survive
    let mut last: Vec<usize> = kept[5..].to_vec();
    last.sort();
    assert_eq!(last, vec![0, 6]);
    assert!(s[5..].iter().all(|t| t.1 == 2 && t.2 == f64::INFINITY));
    // constraints: an infeasible point never beats a feasible one
    let v = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0];
    let s = survival(&pts, Some(&v), 8);
    assert!(!s.iter().any(|t| t.0 == 7));
}

#[test]
fn nsga2_generation_survivors_are_whole_fronts_of_parents_and_offspring() {
    let problem = Schaffer2::new(4);
    let mut alg = Nsga2::new(Nsga2Params {
        population_size: 31, // odd on purpose
        ..Nsga2Params::default()
    });
    drive(
        &problem,
        &mut alg,
        3,
        25,
        |alg, batch, evaluated, before| {
            assert_eq!(batch.len(), 31);
            assert_eq!(alg.population().len(), 31);
            let combined: Vec<Solution> = before.iter().chain(evaluated).cloned().collect();
            let ranks = moo::sorting::rank(&combined, None);
            let worst = *alg.ranks().iter().max().unwrap();
            // every point of a front better than the worst kept front survives
            for (c, &r) in ranks.iter().enumerate() {
                if r < worst {
                    assert!(
                        alg.population().iter().any(|p| p == &combined[c]),
                        "a rank-{r} point was dropped while rank {worst} survived"
                    );
                }
            }
            // reported ranks are the ranks in P ∪ Q
            for (p, &r) in alg.population().iter().zip(alg.ranks()) {
                let c = combined.iter().position(|q| q == p).unwrap();
                assert_eq!(ranks[c], r);
            }
            for x in batch {
                assert!(problem.bounds().contains(x));
            }
        },
    );
    let ps = alg.pareto_set();
    assert!(!ps.is_empty());
    assert!(alg.ranks().iter().filter(|&&r| r == 0).count() == ps.len());
}

fn bits(result: &RunResult) -> Vec<u64> {
    result
        .pareto_set
        .iter()
        .flat_map(|s| s.x.iter().chain(&s.objectives).chain([&s.violation]))
        .map(|v| v.to_bits())
        .collect()
}

#[test]
fn both_algorithms_are_bit_identical_for_one_and_four_threads() {
    let problems: [&dyn Problem; 2] = [&Schaffer2::new(5), &BinhKorn::new()];
    for problem in problems {
        let mopso = |threads| {
            let params = MopsoParams {
                swarm_size: 40,
                repository_size: 25,
                ..MopsoParams::default()
            };
            Executor::new(problem, Mopso::new(params))
                .seed(77)
                .threads(Some(threads))
                .termination(Termination::MaxIterations(30))
                .run()
                .unwrap()
        };
        let nsga2 = |threads| {
            let params = Nsga2Params {
                population_size: 40,
                ..Nsga2Params::default()
            };
            Executor::new(problem, Nsga2::new(params))
                .seed(77)
                .threads(Some(threads))
                .termination(Termination::MaxIterations(30))
                .run()
                .unwrap()
        };
        let (a, b) = (mopso(1), mopso(4));
        assert!(a.pareto_set.len() > 5);
        assert_eq!(bits(&a), bits(&b), "mopso on {}", problem.name());
        let (a, b) = (nsga2(1), nsga2(4));
        assert!(a.pareto_set.len() > 5);
        assert_eq!(bits(&a), bits(&b), "nsga2 on {}", problem.name());
    }
}

#[test]
fn constrained_binh_korn_ends_feasible_and_spread() {
    let problem = BinhKorn::new();
    let runs = [
        Executor::new(&problem, Mopso::new(MopsoParams::default()))
            .seed(9)
            .termination(Termination::MaxIterations(60))
            .run()
            .unwrap(),
        Executor::new(&problem, Nsga2::new(Nsga2Params::default()))
            .seed(9)
            .termination(Termination::MaxIterations(60))
            .run()
            .unwrap(),
    ];
    for r in &runs {
        assert!(
            r.pareto_set.len() >= 30,
            "{}: {}",
            r.algorithm,
            r.pareto_set.len()
        );
        assert!(
            r.pareto_set.iter().all(Solution::is_feasible),
            "{}",
            r.algorithm
        );
        // the Binh–Korn front spans f1 ∈ [0, ~136], f2 ∈ [~4, 50]
        let f1_max = r
            .pareto_set
            .iter()
            .map(|s| s.objectives[0])
            .fold(0.0, f64::max);
        let f2_max = r
            .pareto_set
            .iter()
            .map(|s| s.objectives[1])
            .fold(0.0, f64::max);
        assert!(
            f1_max > 100.0 && f2_max > 40.0,
            "{}: {f1_max} {f2_max}",
            r.algorithm
        );
        assert_mutually_nondominated(&r.pareto_set, r.algorithm == "nsga2");
    }
}

#[test]
fn bad_parameters_are_typed_errors() {
    let problem = Schaffer2::new(2);
    let err = |alg_result: Result<RunResult, MooError>| alg_result.unwrap_err();
    let run_m = |p: MopsoParams| Executor::new(&problem, Mopso::new(p)).run();
    let run_n = |p: Nsga2Params| Executor::new(&problem, Nsga2::new(p)).run();
    assert!(matches!(
        err(run_m(MopsoParams {
            swarm_size: 1,
            ..MopsoParams::default()
        })),
        MooError::PopulationTooSmall { got: 1, .. }
    ));
    assert!(matches!(
        err(run_n(Nsga2Params {
            population_size: 1,
            ..Nsga2Params::default()
        })),
        MooError::PopulationTooSmall { got: 1, .. }
    ));
    let e = err(run_m(MopsoParams {
        mutation_rate: Some(0.0),
        ..MopsoParams::default()
    }));
    assert!(e.to_string().contains("mutation_rate"), "{e}");
    let e = err(run_m(MopsoParams {
        inertia: f64::NAN,
        ..MopsoParams::default()
    }));
    assert!(e.to_string().contains("inertia"), "{e}");
    let e = err(run_m(MopsoParams {
        velocity_clamp: Some(-0.5),
        ..MopsoParams::default()
    }));
    assert!(e.to_string().contains("velocity_clamp"), "{e}");
    let e = err(run_m(MopsoParams {
        ndiv: 0,
        ..MopsoParams::default()
    }));
    assert!(e.to_string().contains("ndiv"), "{e}");
    let e = err(run_m(MopsoParams {
        grid_inflation: -1.0,
        ..MopsoParams::default()
    }));
    assert!(e.to_string().contains("grid_inflation"), "{e}");
    let e = err(run_n(Nsga2Params {
        crossover_probability: 1.5,
        ..Nsga2Params::default()
    }));
    assert!(e.to_string().contains("crossover_probability"), "{e}");
    let e = err(run_n(Nsga2Params {
        mutation_probability: Some(-0.1),
        ..Nsga2Params::default()
    }));
    assert!(e.to_string().contains("mutation_probability"), "{e}");
    let e = err(run_n(Nsga2Params {
        crossover_eta: f64::INFINITY,
        ..Nsga2Params::default()
    }));
    assert!(e.to_string().contains("crossover_eta"), "{e}");
    // an odd population costs exactly N evaluations per generation
    let r = Executor::new(
        &problem,
        Nsga2::new(Nsga2Params {
            population_size: 7,
            ..Nsga2Params::default()
        }),
    )
    .termination(Termination::MaxIterations(3))
    .run()
    .unwrap();
    assert_eq!(r.evaluations, 28);
    assert_eq!(r.population.len(), 7);
}

// ------------------------------------------------------ property tests ----

mod props {
    use super::*;
    use proptest::prelude::*;

    fn point_sets() -> impl Strategy<Value = Vec<Vec<f64>>> {
        (1usize..5).prop_flat_map(|m| {
            // a few distinct levels so that ties and edge hits happen
            prop::collection::vec(prop::collection::vec(-3i32..4, m), 1..40).prop_map(|rows| {
                rows.into_iter()
                    .map(|r| r.into_iter().map(|v| f64::from(v) * 0.5).collect())
                    .collect()
            })
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]

        #[test]
        fn grid_cells_partition_the_points(pts in point_sets(), ndiv in 1usize..12, keep in 0usize..40, seed in 0u64..1000) {
            for rule in [GridRule::Floor, GridRule::LinspaceEdges] {
                let mut g = Grid::build(&pts, ndiv, rule).unwrap();
                let mut seen = vec![0usize; pts.len()];
                for cell in g.cells() {
                    for &i in &cell.members {
                        seen[i] += 1;
                        prop_assert_eq!(g.cell_of(i), &cell.coords[..]);
                    }
                    prop_assert!(cell.coords.iter().all(|&c| c < ndiv));
                }
                prop_assert!(seen.iter().all(|&s| s == 1));
                // identical points share a cell, and a point's cell is a
                // monotone function of its objective values
                for (i, pi) in pts.iter().enumerate() {
                    for (j, pj) in pts.iter().enumerate() {
                        for (m, (a, b)) in pi.iter().zip(pj).enumerate() {
                            if a <= b {
                                prop_assert!(g.cell_of(i)[m] <= g.cell_of(j)[m]);
                            }
                        }
                    }
                }
                let mut rng = RngStreams::new(seed).population(1, Purpose::Archive);
                let max_before = g.cells().iter().map(|c| c.members.len()).max().unwrap();
                let removed = g.prune_most_crowded(keep, &mut rng);
                prop_assert_eq!(g.live(), keep.min(pts.len()));
                prop_assert_eq!(removed.len(), pts.len() - g.live());
                let max_after = g.cells().iter().map(|c| c.members.len()).max().unwrap();
                prop_assert!(max_after <= max_before);
                if g.live() > 0 {
                    let l = g.select_leader(&mut rng).unwrap();
                    prop_assert!(!removed.contains(&l));
                }
            }
        }

        #[test]
        fn grid_rules_differ_only_on_edges(pts in point_sets(), ndiv in 1usize..12) {
            let f = Grid::build(&pts, ndiv, GridRule::Floor).unwrap();
            let e = Grid::build(&pts, ndiv, GridRule::LinspaceEdges).unwrap();
            for i in 0..pts.len() {
                for (a, b) in f.cell_of(i).iter().zip(e.cell_of(i)) {
                    // the edge rule puts a point on an interior edge one cell
                    // lower (hand-made test above); rounding of the edges
                    // may move a point near an edge by one cell either way,
                    // never further
                    prop_assert!(a.abs_diff(*b) <= 1, "{} vs {}", a, b);
                }
            }
        }

        #[test]
        fn variation_operators_stay_in_the_box(
            lo in prop::collection::vec(-10.0f64..10.0, 1..8),
            widths in prop::collection::vec(0.0f64..5.0, 8),
            fa in prop::collection::vec(0.0f64..=1.0, 8),
            fb in prop::collection::vec(0.0f64..=1.0, 8),
            p in 0.0f64..=1.0,
            seed in 0u64..1000,
        ) {
            let d = lo.len();
            let hi: Vec<f64> = lo.iter().zip(&widths).map(|(l, w)| l + w).collect();
            let b = Bounds::new(lo.clone(), hi).unwrap();
            let at = |f: &[f64]| (0..d).map(|k| lo[k] + f[k] * widths[k]).collect::<Vec<f64>>();
            let (pa, pb) = (at(&fa), at(&fb));
            prop_assert!(b.contains(&pa) && b.contains(&pb));
            let mut rng = RngStreams::new(seed).stream(1, 0, Purpose::Crossover);
            let (c1, c2) = sbx(&pa, &pb, &b, 15.0, 0.5, &mut rng);
            prop_assert!(b.contains(&c1) && b.contains(&c2), "{:?} {:?}", c1, c2);
            let mut x = pa.clone();
            polynomial_mutation(&mut x, &b, 20.0, p, &mut rng);
            prop_assert!(b.contains(&x), "{:?}", x);
            let mut y = pb.clone();
            let changed = coello_mutation(&mut y, &b, p, &mut rng);
            prop_assert!(b.contains(&y), "{:?}", y);
            let n_changed = (0..d).filter(|&k| y[k] != pb[k]).count();
            prop_assert!(n_changed <= 1);
            if changed.is_none() {
                prop_assert_eq!(n_changed, 0);
            }
        }
    }
}
