//! Behaviour of the jellyfish family (JS, MOJS, PVDE-MOJS) and its shared
//! operators: things that can go wrong, checked against values derived by
//! hand from `algorithms.md` §1–§3, not against the code's own output.

use moo::algorithm::{Algorithm, Context};
use moo::algorithms::jellyfish::{
    time_control, JellyfishConstants, JellyfishParams, JellyfishSearch, Scalarization,
};
use moo::algorithms::mojs::{opposite_point, Mojs, MojsParams};
use moo::algorithms::operators::boundary::{clamp, periodic_wrap, wrap_value};
use moo::algorithms::operators::chaotic::{
    is_forbidden, logistic_init, LogisticSequence, FORBIDDEN, FORBIDDEN_TOLERANCE,
};
use moo::algorithms::operators::de::{de_rand_1_bin, f_schedule, pick_partners, F_END, F_START};
use moo::algorithms::operators::levy::{mantegna_sigma, Levy};
use moo::algorithms::pvde_mojs::{
    takes_trial, weighted_sum_leader, ArchiveCrowding, BoundaryMode, DeMode, Leader, PvdeMojs,
    PvdeMojsParams, SelectionCrowding, TimeControlMode,
};
use moo::executor::evaluate_batch;
use moo::observer::{Observer, Progress};
use moo::rng::{Purpose, RngStreams};
use moo::testing::{BinhKorn, Schaffer2};
use moo::{Bounds, Evaluation, Executor, MooError, Problem, RunResult, Solution, Termination};
use proptest::prelude::*;

// ---------------------------------------------------------------- helpers

fn sol(f: &[f64], violation: f64) -> Solution {
    Solution::new(
        vec![],
        Evaluation {
            objectives: f.to_vec(),
            constraints: vec![violation],
        },
    )
}

fn bits(result: &RunResult) -> Vec<u64> {
    result
        .pareto_set
        .iter()
        .chain(&result.population)
        .flat_map(|s| s.x.iter().chain(&s.objectives).chain([&s.violation]))
        .map(|v| v.to_bits())
        .collect()
}

/// IGD of `set` against `n` points of Schaffer2's analytic front
/// (`x_d = s ∈ [0, 2]`: `f1 = n s²`, `f2 = n (s − 2)²`).
fn schaffer2_igd(set: &[Solution], n_var: usize) -> f64 {
    let n = n_var as f64;
    let samples = 400;
    let mut total = 0.0;
    for k in 0..samples {
        let s = 2.0 * k as f64 / (samples - 1) as f64;
        let (f1, f2) = (n * s * s, n * (s - 2.0) * (s - 2.0));
        let d = set
            .iter()
            .map(|a| ((a.objectives[0] - f1).powi(2) + (a.objectives[1] - f2).powi(2)).sqrt())
            .fold(f64::INFINITY, f64::min);
        total += d;
    }
    total / samples as f64
}

struct Sphere {
    bounds: Bounds,
}
impl Problem for Sphere {
    fn name(&self) -> &str {
        "sphere"
    }
    fn n_obj(&self) -> usize {
        1
    }
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn evaluate(&self, x: &[f64], out: &mut Evaluation) {
        out.objectives[0] = x.iter().map(|v| (v - 1.0) * (v - 1.0)).sum();
    }
}

/// Every point violates both constraint groups: elimination always fires.
struct AlwaysInfeasible {
    bounds: Bounds,
    names: Vec<String>,
}
impl Problem for AlwaysInfeasible {
    fn name(&self) -> &str {
        "always-infeasible"
    }
    fn n_obj(&self) -> usize {
        2
    }
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn constraint_names(&self) -> &[String] {
        &self.names
    }
    fn evaluate(&self, x: &[f64], out: &mut Evaluation) {
        out.objectives[0] = x[0];
        out.objectives[1] = 1.0 - x[0];
        out.constraints[0] = 1.0 + x[0];
        out.constraints[1] = 1.0;
    }
}

/// Drives an algorithm's initialisation by hand, returning every batch it
/// evaluated.
fn initialise<A: Algorithm>(alg: &mut A, ctx: &mut Context<'_>) -> Vec<Vec<Solution>> {
    let mut batches = Vec::new();
    while !ctx.initialized {
        let batch = alg.ask(ctx);
        assert!(!batch.is_empty());
        let evaluated = evaluate_batch(ctx.problem, batch).unwrap();
        batches.push(evaluated.clone());
        let step = alg.tell(ctx, evaluated);
        ctx.advance(step);
    }
    batches
}

struct CapWatch {
    cap: usize,
    max_seen: usize,
    iterations: usize,
}
impl Observer for CapWatch {
    fn on_start(&mut self, p: &Progress<'_>) {
        self.max_seen = self.max_seen.max(p.pareto_set.len());
    }
    fn on_iteration(&mut self, p: &Progress<'_>) {
        self.iterations += 1;
        self.max_seen = self.max_seen.max(p.pareto_set.len());
        assert!(
            p.pareto_set.len() <= self.cap,
            "archive grew to {}",
            p.pareto_set.len()
        );
    }
}

// ---------------------------------------------------------------- operators

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn de_trial_keeps_at_least_one_donor_coordinate(seed in any::<u64>(), d in 1usize..12, cr in 0.0f64..=1.0) {
        // target 0, donor V = 1 + 0.5 (3 − 1) = 2 everywhere: each coordinate
        // of the trial tells where it came from.
        let target = vec![0.0; d];
        let mut out = vec![f64::NAN; d];
        let mut rng = RngStreams::new(seed).stream(1, 0, Purpose::Crossover);
        let n = de_rand_1_bin(&target, &vec![1.0; d], &vec![3.0; d], &vec![1.0; d], 0.5, cr, &mut rng, &mut out);
        let from_donor = out.iter().filter(|&&v| v == 2.0).count();
        prop_assert!(out.iter().all(|&v| v == 0.0 || v == 2.0));
        prop_assert!(from_donor >= 1);
        prop_assert_eq!(n, from_donor);
    }

    #[test]
    fn de_trial_with_cr_zero_mutates_exactly_one_and_cr_one_all(seed in any::<u64>(), d in 1usize..12) {
        let target = vec![0.0; d];
        let mut out = vec![0.0; d];
        let mut rng = RngStreams::new(seed).stream(1, 0, Purpose::Crossover);
        de_rand_1_bin(&target, &vec![1.0; d], &vec![3.0; d], &vec![1.0; d], 0.5, 0.0, &mut rng, &mut out);
        prop_assert_eq!(out.iter().filter(|&&v| v == 2.0).count(), 1);
        de_rand_1_bin(&target, &vec![1.0; d], &vec![3.0; d], &vec![1.0; d], 0.5, 1.0, &mut rng, &mut out);
        prop_assert_eq!(out.iter().filter(|&&v| v == 2.0).count(), d);
    }

    #[test]
    fn de_partners_are_distinct_and_not_the_target(seed in any::<u64>(), n in 4usize..40, i_frac in 0.0f64..1.0) {
        let i = ((n as f64 * i_frac) as usize).min(n - 1);
        let mut rng = RngStreams::new(seed).stream(1, i as u64, Purpose::Selection);
        let [a, b, c] = pick_partners(i, n, &mut rng).unwrap();
        prop_assert!(a < n && b < n && c < n);
        prop_assert!(a != b && b != c && a != c);
        prop_assert!(a != i && b != i && c != i);
    }

    #[test]
    fn periodic_wrap_maps_into_the_box(
        seed in any::<u64>(),
        lo in -100.0f64..100.0,
        width in 0.0f64..50.0,
        v in prop_oneof![
            -1e3f64..1e3,
            -1e300f64..1e300,
            Just(f64::NAN),
            Just(f64::INFINITY),
            Just(f64::NEG_INFINITY),
            Just(f64::MAX),
            Just(-f64::MAX),
        ],
    ) {
        let hi = lo + width;
        let bounds = Bounds::new(vec![lo], vec![hi]).unwrap();
        let mut x = vec![v];
        let mut rng = RngStreams::new(seed).stream(1, 0, Purpose::Boundary);
        periodic_wrap(&mut x, &bounds, &mut rng);
        prop_assert!(x[0] >= lo && x[0] <= hi, "{v} -> {} not in [{lo}, {hi}]", x[0]);
        if v >= lo && v <= hi {
            prop_assert_eq!(x[0], v); // identity inside the box
        }
        let mut y = vec![v];
        clamp(&mut y, &bounds, &mut rng);
        prop_assert!(y[0] >= lo && y[0] <= hi);
    }

    #[test]
    fn periodic_wrap_is_periodic(x in 0.0f64..4.0, k in -50i32..50) {
        // [−1, 3], width 4: x shifted by k widths comes back to x
        let shifted = -1.0 + x + 4.0 * k as f64;
        let w = wrap_value(shifted, -1.0, 3.0).unwrap();
        let expected = -1.0 + x;
        // on the seam both ends are the same point of the circle
        let diff = (w - expected).abs().min(4.0 - (w - expected).abs());
        prop_assert!(diff < 1e-9, "{shifted} -> {w}, expected {expected}");
    }

    #[test]
    fn time_control_stays_under_its_envelope(t_max in 1usize..500, t_frac in 0.0f64..=1.0, r in 0.0f64..1.0) {
        let t = ((t_max as f64 * t_frac) as usize).clamp(1, t_max);
        let c = time_control(t, t_max, r);
        prop_assert!(c >= 0.0);
        prop_assert!(c <= 1.0 - t as f64 / t_max as f64 + 1e-15);
    }

    #[test]
    fn logistic_sequence_stays_in_the_open_unit_interval(seed in any::<u64>(), d in 1usize..8) {
        let mut seq = LogisticSequence::new(d, 4.0, RngStreams::new(seed).population(0, Purpose::Init));
        let z1 = seq.next_unit().to_vec();
        for z in &z1 {
            for f in FORBIDDEN {
                prop_assert!((z - f).abs() > FORBIDDEN_TOLERANCE);
            }
        }
        let mut prev = z1;
        for _ in 0..300 {
            let z = seq.next_unit().to_vec();
            for (k, (&a, &b)) in prev.iter().zip(&z).enumerate() {
                prop_assert!(b > 0.0 && b < 1.0, "component {k} left (0,1): {b}");
                let mapped = 4.0 * a * (1.0 - a);
                // either the map or a guarded re-seed (only near 0 or 1)
                prop_assert!(b == mapped || !(mapped > 1e-12 && mapped < 1.0 - 1e-12));
            }
            prev = z;
        }
    }
}

#[test]
fn f_schedule_endpoints_and_shape() {
    assert_eq!(f_schedule(1, 50, F_START, F_END), 0.9);
    assert_eq!(f_schedule(50, 50, F_START, F_END), 0.1);
    assert_eq!(f_schedule(1, 1, F_START, F_END), 0.9);
    assert_eq!(f_schedule(1, 2, F_START, F_END), 0.9);
    assert_eq!(f_schedule(2, 2, F_START, F_END), 0.1);
    // midpoint of T = 51 is t = 26: 0.9 − 0.8·25/50 = 0.5
    assert!((f_schedule(26, 51, F_START, F_END) - 0.5).abs() < 1e-15);
    let fs: Vec<f64> = (1..=50)
        .map(|t| f_schedule(t, 50, F_START, F_END))
        .collect();
    assert!(fs.windows(2).all(|w| w[1] < w[0]));
}

#[test]
fn forbidden_seed_components_are_redrawn_and_collapse_is_guarded() {
    let rng = RngStreams::new(5).population(0, Purpose::Init);
    let seed = vec![0.0, 0.25, 0.5, 0.75, 1.0, 0.3, 0.5 + 2e-9];
    let mut seq = LogisticSequence::with_seed(seed.clone(), 4.0, rng);
    let z1 = seq.next_unit().to_vec();
    for (k, &z) in z1.iter().enumerate().take(5) {
        assert!(
            !is_forbidden(z),
            "component {k} kept the forbidden value {z}"
        );
        assert_ne!(z, seed[k]);
    }
    assert_eq!(z1[5], 0.3);
    assert_eq!(z1[6], 0.5 + 2e-9); // outside the 1e-9 tolerance: kept
    let z2 = seq.next_unit().to_vec();
    assert!((z2[5] - 4.0 * 0.3 * 0.7).abs() < 1e-15);
    // 4(0.5+ε)(0.5−ε) = 1 − 4ε² rounds to 1: the guard re-seeds it
    assert!(z2[6] > 0.0 && z2[6] < 1.0 - 1e-12, "collapsed to {}", z2[6]);
    let z3 = seq.next_unit();
    assert!(z3.iter().all(|&z| z > 0.0 && z < 1.0));
}

#[test]
fn logistic_init_maps_into_the_bounds() {
    let bounds = Bounds::new(vec![-5.0, 10.0, 0.0], vec![5.0, 10.0, 1e-3]).unwrap();
    let rng = RngStreams::new(9).population(0, Purpose::Init);
    let (points, _) = logistic_init(200, &bounds, 4.0, rng);
    assert_eq!(points.len(), 200);
    assert!(points.iter().all(|p| bounds.contains(p)));
    assert!(points.iter().all(|p| p[1] == 10.0));
    // the orbit spreads over the box: both halves of the first axis visited
    assert!(points.iter().any(|p| p[0] < -2.5) && points.iter().any(|p| p[0] > 2.5));
}

#[test]
fn levy_sigma_matches_mantegna() {
    // Γ(2.5) sin(0.75π) / (Γ(1.25) · 1.5 · 2^0.25) = 0.581..., ^(1/1.5) = 0.6966
    assert!((mantegna_sigma(1.5) - 0.6966).abs() < 5e-5);
    // β = 1: Γ(2) sin(π/2) / (Γ(1) · 1 · 1) = 1
    assert!((mantegna_sigma(1.0) - 1.0).abs() < 1e-12);
    let levy = Levy::mojs();
    assert!((levy.sigma_u() - 0.6966).abs() < 5e-5);
    // the step is heavy-tailed and symmetric: median |L| ≈ 0.01·σ_u·0.6745·(med of 1/|v|^{2/3})
    let mut rng = RngStreams::new(1).stream(1, 0, Purpose::Move);
    let mut steps: Vec<f64> = (0..20_000).map(|_| levy.step(&mut rng)).collect();
    let positive = steps.iter().filter(|&&s| s > 0.0).count();
    assert!((positive as f64 / 20_000.0 - 0.5).abs() < 0.02);
    steps.iter_mut().for_each(|s| *s = s.abs());
    steps.sort_by(f64::total_cmp);
    let max = steps[steps.len() - 1];
    let median = steps[steps.len() / 2];
    assert!(
        max > 100.0 * median,
        "not heavy-tailed: max {max}, median {median}"
    );
    assert!(Levy::new(0.0, 0.01).is_err() && Levy::new(1.5, -1.0).is_err());
}

#[test]
fn opposition_maps_x_to_lb_plus_ub_minus_x() {
    let bounds = Bounds::new(vec![-2.0, 0.0, 10.0], vec![4.0, 1.0, 20.0]).unwrap();
    let mut x = vec![-2.0, 0.25, 13.0];
    opposite_point(&mut x, &bounds);
    assert_eq!(x, vec![4.0, 0.75, 17.0]);
    opposite_point(&mut x, &bounds);
    assert_eq!(x, vec![-2.0, 0.25, 13.0]);
}

#[test]
fn tuned_mojs_mutates_one_coordinate_per_candidate_in_iteration_one() {
    // Same e_c, with and without the mutation: p(1) = 1, so in iteration 1
    // every candidate differs from its unmutated twin in exactly one
    // coordinate (the streams of the other draws are shared); p(T) = 0, so
    // in the last iteration none does.
    let problem = Schaffer2::new(5);
    let base = MojsParams {
        population_size: 20,
        ..MojsParams::untuned()
    };
    let mutated = MojsParams {
        mutation_rate: Some(0.15),
        ..base.clone()
    };
    let mut ca = Context::new(&problem, RngStreams::new(77), 3);
    let mut cb = ca;
    let mut a = Mojs::new(base).unwrap();
    let mut b = Mojs::new(mutated).unwrap();
    initialise(&mut a, &mut ca);
    initialise(&mut b, &mut cb);
    for t in 1..=3 {
        let xa = a.ask(&ca);
        let xb = b.ask(&cb);
        for (i, (u, v)) in xa.iter().zip(&xb).enumerate() {
            let differing = u.iter().zip(v).filter(|(p, q)| p != q).count();
            match t {
                1 => assert_eq!(differing, 1, "candidate {i} at t = 1"),
                3 => assert_eq!(differing, 0, "candidate {i} at t = T"),
                _ => assert!(differing <= 1),
            }
            assert!(problem.bounds().contains(v));
        }
        // keep the two runs in step: both tell the unmutated batch
        let evaluated = evaluate_batch(&problem, xa).unwrap();
        ca.advance(a.tell(&ca, evaluated.clone()));
        cb.advance(b.tell(&cb, evaluated));
    }
    assert!(b.name() == "mojs-tuned" && a.name() == "mojs");
}

// ---------------------------------------------------------------- selection

#[test]
fn archive_crowding_h_by_hand() {
    // archive on f2 = 4 − f1 (ranges 4 in both objectives)
    let archive = [[0.0, 4.0], [1.0, 3.0], [2.0, 2.0], [4.0, 0.0]];
    let h = ArchiveCrowding::new(&archive);
    assert_eq!(h.len(), 4);
    // member (1,3): its own copy removed, neighbours 0 and 2 in both objectives
    assert_eq!(h.h(&[1.0, 3.0]), 2.0 / 4.0 + 2.0 / 4.0);
    // member (2,2): neighbours 1 and 4
    assert_eq!(h.h(&[2.0, 2.0]), 3.0 / 4.0 + 3.0 / 4.0);
    // newcomer (3,1): between 2 and 4 (f1), between 0 and 2 (f2)
    assert_eq!(h.h(&[3.0, 1.0]), 2.0 / 4.0 + 2.0 / 4.0);
    // a newcomer beyond an extreme is a boundary point
    assert_eq!(h.h(&[-1.0, 6.0]), f64::INFINITY);
    // a newcomer sharing f1 with a member: pred = succ = 1 in f1
    assert_eq!(h.h(&[1.0, 2.5]), 0.0 / 4.0 + 1.0 / 4.0);
    // two archive members: |S| ≤ 2 for a member, 3 for a newcomer
    let small = ArchiveCrowding::new(&[[0.0, 1.0], [1.0, 0.0]]);
    assert_eq!(small.h(&[0.0, 1.0]), f64::INFINITY);
    assert_eq!(small.h(&[0.5, 0.5]), 1.0 + 1.0);
}

#[test]
fn pareto_crowding_selection_rule() {
    let archive = [[0.0, 4.0], [1.0, 3.0], [2.0, 2.0], [4.0, 0.0]];
    let h = ArchiveCrowding::new(&archive);
    // dominating trial taken, dominated trial rejected
    assert!(takes_trial(
        &sol(&[2.0, 2.0], 0.0),
        &sol(&[1.5, 1.5], 0.0),
        &h
    ));
    assert!(!takes_trial(
        &sol(&[1.5, 1.5], 0.0),
        &sol(&[2.0, 2.0], 0.0),
        &h
    ));
    // identical objective vectors keep the target
    assert!(!takes_trial(
        &sol(&[2.0, 2.0], 0.0),
        &sol(&[2.0, 2.0], 0.0),
        &h
    ));
    assert!(!takes_trial(
        &sol(&[3.0, 3.0], 1.0),
        &sol(&[3.0, 3.0], 1.0),
        &h
    ));
    // feasibility first: a feasible trial beats an infeasible target
    assert!(takes_trial(
        &sol(&[0.0, 0.0], 0.5),
        &sol(&[9.0, 9.0], 0.0),
        &h
    ));
    assert!(!takes_trial(
        &sol(&[9.0, 9.0], 0.0),
        &sol(&[0.0, 0.0], 0.5),
        &h
    ));
    // mutually non-dominated: larger H wins — (3,1) has H = 1, member
    // (1,3) has H = 1 too → tie keeps the target; (2,2) has 1.5 > 1
    assert!(!takes_trial(
        &sol(&[1.0, 3.0], 0.0),
        &sol(&[3.0, 1.0], 0.0),
        &h
    ));
    assert!(takes_trial(
        &sol(&[3.0, 1.0], 0.0),
        &sol(&[2.0, 2.0], 0.0),
        &h
    ));
    assert!(!takes_trial(
        &sol(&[2.0, 2.0], 0.0),
        &sol(&[3.0, 1.0], 0.0),
        &h
    ));
    // a trial beyond an extreme (∞) beats a finite target
    assert!(takes_trial(
        &sol(&[2.0, 2.0], 0.0),
        &sol(&[-1.0, 6.0], 0.0),
        &h
    ));
    // ∞ vs ∞ keeps the target: both extremes of the archive
    assert!(!takes_trial(
        &sol(&[0.0, 4.0], 0.0),
        &sol(&[4.0, 0.0], 0.0),
        &h
    ));
    // with a one-member archive everything is ∞ (|S| ≤ 2)
    let lone = ArchiveCrowding::new(&[[1.0, 1.0]]);
    assert!(!takes_trial(
        &sol(&[0.0, 2.0], 0.0),
        &sol(&[2.0, 0.0], 0.0),
        &lone
    ));
}

#[test]
fn weighted_sum_leader_by_hand() {
    // archive ranges: f1 ∈ [0, 4], f2 ∈ [0, 8]
    let members = [
        sol(&[0.0, 8.0], 0.0), // 0.5·0 + 0.5·1 = 0.5
        sol(&[1.0, 2.0], 0.0), // 0.5·0.25 + 0.5·0.25 = 0.25
        sol(&[2.0, 1.0], 0.0), // 0.5·0.5 + 0.5·0.125 = 0.3125
        sol(&[4.0, 0.0], 0.0), // 0.5
    ];
    assert_eq!(weighted_sum_leader(&members, &[0.5, 0.5], 100.0), Some(1));
    // weights favouring f2 move the leader along the front
    assert_eq!(weighted_sum_leader(&members, &[0.1, 0.9], 100.0), Some(3));
    // the penalty p·L pushes an infeasible member out of the lead
    let mut with_violation = members.clone();
    with_violation[1] = sol(&[1.0, 2.0], 0.01); // 0.25 + 100·0.01 = 1.25
    assert_eq!(
        weighted_sum_leader(&with_violation, &[0.5, 0.5], 100.0),
        Some(2)
    );
    // ties go to the lowest index; a zero-range objective contributes 0
    let flat = [sol(&[1.0, 3.0], 0.0), sol(&[1.0, 3.0], 0.0)];
    assert_eq!(weighted_sum_leader(&flat, &[0.5, 0.5], 100.0), Some(0));
    assert_eq!(weighted_sum_leader(&[], &[0.5, 0.5], 100.0), None);
}

#[test]
fn pvde_selection_uses_the_archive_frozen_at_iteration_start() {
    // Replays iterations by hand: every individual ends as its target or its
    // trial exactly as `takes_trial` against the start-of-iteration archive
    // says. With `Both`, which individuals got two trials is internal, so
    // only "changed individuals became one of this iteration's trials" and
    // the batch size are checked.
    let problem = BinhKorn::new();
    for de_mode in [DeMode::ReplaceActive, DeMode::Both] {
        let mut alg = PvdeMojs::new(PvdeMojsParams {
            population_size: 24,
            archive_size: 10,
            de_mode,
            ..Default::default()
        })
        .unwrap();
        let mut ctx = Context::new(&problem, RngStreams::new(11), 30);
        initialise(&mut alg, &mut ctx);
        let mut changed = 0;
        for _ in 0..30 {
            let before = alg.population().to_vec();
            let crowding = ArchiveCrowding::new(alg.archive().members());
            let batch = alg.ask(&ctx);
            let evaluated = evaluate_batch(&problem, batch).unwrap();
            ctx.advance(alg.tell(&ctx, evaluated.clone()));
            let now = alg.population();
            if de_mode == DeMode::ReplaceActive {
                assert_eq!(evaluated.len(), 24);
                for (i, trial) in evaluated.iter().enumerate() {
                    let expected = if takes_trial(&before[i], trial, &crowding) {
                        trial
                    } else {
                        &before[i]
                    };
                    assert_eq!(&now[i], expected, "individual {i}");
                }
            } else {
                assert!((24..=48).contains(&evaluated.len()));
                for (i, s) in now.iter().enumerate() {
                    assert!(s == &before[i] || evaluated.contains(s), "individual {i}");
                }
            }
            changed += now.iter().zip(&before).filter(|(a, b)| a != b).count();
            assert!(alg.archive().len() <= 10);
        }
        assert!(changed > 0);
    }
}

// ---------------------------------------------------------------- PVDE init

#[test]
fn initial_elimination_removes_only_infeasible_and_counts_evaluations() {
    let problem = BinhKorn::new();
    let params = PvdeMojsParams {
        population_size: 100,
        ..Default::default()
    };
    let mut total_eliminated = 0;
    for seed in 0..6 {
        let mut alg = PvdeMojs::new(params.clone()).unwrap();
        let mut ctx = Context::new(&problem, RngStreams::new(seed), 5);
        let batches = initialise(&mut alg, &mut ctx);
        let first = &batches[0];
        assert_eq!(first.len(), 100);
        let extra: usize = batches[1..].iter().map(Vec::len).sum();
        assert_eq!(extra, alg.initial_replacements());
        let pop = alg.population();
        assert_eq!(pop.len(), 100);
        // every feasible initial individual is still in its slot; a changed
        // slot held an infeasible one
        let mut changed = 0;
        for (slot, (before, now)) in first.iter().zip(pop).enumerate() {
            if before.is_feasible() {
                assert_eq!(
                    before, now,
                    "feasible individual in slot {slot} was eliminated"
                );
            } else if before != now {
                changed += 1;
            }
        }
        assert!(changed <= alg.initial_replacements());
        // a replacement batch is never larger than the infeasible part of
        // the batch before it (only infeasible individuals are eliminated)
        for w in batches.windows(2) {
            assert!(w[1].len() <= w[0].iter().filter(|s| !s.is_feasible()).count());
        }
        total_eliminated += alg.initial_eliminations();

        // the executor counts those extra evaluations against the budget
        let r = Executor::new(&problem, PvdeMojs::new(params.clone()).unwrap())
            .seed(seed)
            .termination(Termination::MaxIterations(5))
            .run()
            .unwrap();
        assert_eq!(r.evaluations, 100 * 6 + alg.initial_replacements());
        assert_eq!(r.history[0].evaluations, 100 + alg.initial_replacements());
    }
    // Binh–Korn's infeasible corner is ≈ 7 % of the box and k/K = 1/2: over
    // six seeds some individuals must have been eliminated
    assert!(total_eliminated > 0);
}

#[test]
fn initial_elimination_stops_at_the_resample_cap() {
    let problem = AlwaysInfeasible {
        bounds: Bounds::uniform(2, 0.0, 1.0).unwrap(),
        names: vec!["a".into(), "b".into()],
    };
    for (cap, expected) in [(None, 10 * 8), (Some(5), 5), (Some(0), 0)] {
        let params = PvdeMojsParams {
            population_size: 8,
            archive_size: 8,
            init_resample_cap: cap,
            ..Default::default()
        };
        let r = Executor::new(&problem, PvdeMojs::new(params).unwrap())
            .termination(Termination::MaxIterations(2))
            .run()
            .unwrap();
        // k = K for every point: everyone is eliminated until the cap
        assert_eq!(r.history[0].evaluations, 8 + expected, "cap {cap:?}");
        assert_eq!(r.evaluations, 8 * 3 + expected);
        assert_eq!(r.population.len(), 8);
    }
}

#[test]
fn unconstrained_problems_skip_elimination() {
    let problem = Schaffer2::new(3);
    let r = Executor::new(&problem, PvdeMojs::new(PvdeMojsParams::default()).unwrap())
        .termination(Termination::MaxEvaluations(5100))
        .run()
        .unwrap();
    assert_eq!(r.max_iterations, 50);
    assert_eq!(r.evaluations, 5100);
}

// ---------------------------------------------------------------- archives

fn watch_archive<A: Algorithm>(problem: &dyn Problem, alg: A, cap: usize) {
    let mut watch = CapWatch {
        cap,
        max_seen: 0,
        iterations: 0,
    };
    let r = Executor::new(problem, alg)
        .termination(Termination::MaxIterations(25))
        .observe(&mut watch)
        .run()
        .unwrap();
    assert_eq!(watch.iterations, 25);
    assert!(r.pareto_set.len() <= cap);
    // the front of Schaffer2 is continuous: the archive fills up
    assert_eq!(watch.max_seen, cap);
    // and it stays mutually non-dominated
    for a in &r.pareto_set {
        for b in &r.pareto_set {
            assert!(!moo::dominance::constrained_dominates(a, b));
        }
    }
}

#[test]
fn archives_never_exceed_their_cap() {
    let problem = Schaffer2::new(4);
    let pvde = PvdeMojsParams {
        population_size: 30,
        archive_size: 12,
        ..Default::default()
    };
    watch_archive(&problem, PvdeMojs::new(pvde).unwrap(), 12);
    let mojs = MojsParams {
        population_size: 30,
        archive_size: Some(9),
        ..MojsParams::tuned()
    };
    watch_archive(&problem, Mojs::new(mojs).unwrap(), 9);
}

// ---------------------------------------------------------------- determinism

fn run_threads<A: Algorithm>(
    problem: &dyn Problem,
    make: &dyn Fn() -> A,
    threads: usize,
) -> RunResult {
    Executor::new(problem, make())
        .seed(2024)
        .threads(Some(threads))
        .termination(Termination::MaxIterations(12))
        .run()
        .unwrap()
}

fn assert_thread_invariant<A: Algorithm>(problem: &dyn Problem, make: &dyn Fn() -> A) {
    let a = run_threads(problem, make, 1);
    let b = run_threads(problem, make, 4);
    assert_eq!(a.threads, 1);
    assert_eq!(b.threads, 4);
    assert!(!a.pareto_set.is_empty());
    assert_eq!(
        bits(&a),
        bits(&b),
        "{} differs between 1 and 4 threads",
        a.algorithm
    );
    assert_eq!(a.evaluations, b.evaluations);
    // and the seed matters
    let c = Executor::new(problem, make())
        .seed(2025)
        .termination(Termination::MaxIterations(12))
        .run()
        .unwrap();
    assert_ne!(bits(&a), bits(&c));
}

#[test]
fn every_algorithm_is_bit_identical_for_one_and_four_threads() {
    let constrained = BinhKorn::new();
    let sphere = Sphere {
        bounds: Bounds::uniform(6, -5.0, 5.0).unwrap(),
    };
    assert_thread_invariant(&sphere, &|| {
        JellyfishSearch::new(JellyfishParams {
            population_size: 30,
            ..Default::default()
        })
        .unwrap()
    });
    for mojs in [MojsParams::untuned(), MojsParams::tuned()] {
        assert_thread_invariant(&constrained, &|| {
            Mojs::new(MojsParams {
                population_size: 30,
                ..mojs.clone()
            })
            .unwrap()
        });
    }
    use BoundaryMode::{Clamp, Periodic};
    use DeMode::{AfterActive, Both, Off, ReplaceActive};
    use Leader::{CrowdingTournament, Grid, WeightedSum};
    use SelectionCrowding::{Archive, DominatedZero};
    use TimeControlMode::{PerIndividual, PerIteration};
    for (de_mode, leader, time_control, boundary, selection_crowding) in [
        (ReplaceActive, WeightedSum, PerIteration, Periodic, Archive),
        (AfterActive, Grid, PerIndividual, Clamp, DominatedZero),
        (
            Both,
            CrowdingTournament,
            PerIteration,
            Periodic,
            DominatedZero,
        ),
        (Off, WeightedSum, PerIndividual, Periodic, Archive),
    ] {
        assert_thread_invariant(&constrained, &|| {
            PvdeMojs::new(PvdeMojsParams {
                population_size: 30,
                archive_size: 30,
                de_mode,
                leader,
                time_control,
                boundary,
                selection_crowding,
                ..Default::default()
            })
            .unwrap()
        });
    }
}

// ---------------------------------------------------------------- quality

#[test]
fn js_minimizes_a_sphere() {
    let problem = Sphere {
        bounds: Bounds::uniform(10, -5.0, 5.0).unwrap(),
    };
    for seed in 0..3 {
        let r = Executor::new(
            &problem,
            JellyfishSearch::new(JellyfishParams::default()).unwrap(),
        )
        .seed(seed)
        .termination(Termination::MaxEvaluations(15_000))
        .run()
        .unwrap();
        let best = &r.pareto_set[0];
        assert!(
            best.objectives[0] < 1e-6,
            "seed {seed}: f = {}",
            best.objectives[0]
        );
        assert!(best.x.iter().all(|v| (v - 1.0).abs() < 1e-2));
        // X* is the best of the final population
        assert!(r
            .population
            .iter()
            .all(|s| s.objectives[0] >= best.objectives[0]));
    }
}

#[test]
fn js_handles_constraints_and_scalarizations() {
    // On Binh–Korn, f1 = 4x1² + 4x2² is minimized at (0, 0), which is
    // feasible; with weights (0, 1), f2 = (x1−5)² + (x2−5)² is minimized on
    // the feasible set's corner nearest (5, 5): the best is feasible.
    let problem = BinhKorn::new();
    let first = JellyfishSearch::new(JellyfishParams {
        scalarization: Scalarization::FirstObjective,
        ..Default::default()
    })
    .unwrap();
    let r = Executor::new(&problem, first)
        .termination(Termination::MaxIterations(150))
        .run()
        .unwrap();
    assert!(r.pareto_set[0].is_feasible());
    assert!(r.pareto_set[0].objectives[0] < 1e-6);
    let weighted = JellyfishSearch::new(JellyfishParams {
        scalarization: Scalarization::WeightedSum(vec![0.0, 1.0]),
        ..Default::default()
    })
    .unwrap();
    let r = Executor::new(&problem, weighted)
        .termination(Termination::MaxIterations(150))
        .run()
        .unwrap();
    let best = &r.pareto_set[0];
    assert!(best.is_feasible());
    // x = (5, 3) is feasible ((0)² + 9 ≤ 25) and gives f2 = 4, the minimum
    assert!((best.objectives[1] - 4.0).abs() < 1e-4, "{:?}", best);
}

#[test]
fn multi_objective_algorithms_approach_the_schaffer2_front() {
    let n_var = 3;
    let problem = Schaffer2::new(n_var);
    let budget = Termination::MaxEvaluations(5100);
    let mut report = Vec::new();
    for seed in 0..2 {
        let rs = Executor::new(
            &problem,
            moo::algorithms::random_search::RandomSearch::new(100),
        )
        .seed(seed)
        .termination(budget.clone())
        .run()
        .unwrap();
        let baseline = schaffer2_igd(&rs.pareto_set, n_var);
        report.push(format!("random search seed {seed}: IGD {baseline:.4}"));
        let pvde = Executor::new(&problem, PvdeMojs::new(PvdeMojsParams::default()).unwrap())
            .seed(seed)
            .termination(budget.clone())
            .run()
            .unwrap();
        let mojs = Executor::new(&problem, Mojs::new(MojsParams::untuned()).unwrap())
            .seed(seed)
            .termination(budget.clone())
            .run()
            .unwrap();
        let tuned = Executor::new(&problem, Mojs::new(MojsParams::tuned()).unwrap())
            .seed(seed)
            .termination(budget.clone())
            .run()
            .unwrap();
        for r in [pvde, mojs, tuned] {
            let igd = schaffer2_igd(&r.pareto_set, n_var);
            report.push(format!("{} seed {seed}: IGD {igd:.4}", r.algorithm));
            // The front spans f1, f2 ∈ [0, 12] (arc length ≈ 17): 100 evenly
            // spread points alone leave an IGD of ≈ 0.05. Measured: ≈ 0.1 for
            // both, random search ≈ 0.5 at the same budget.
            assert!(igd < 0.2 && igd < 0.4 * baseline, "{report:?}");
        }
    }
}

// ---------------------------------------------------------------- errors

#[test]
fn bad_configurations_are_typed_errors() {
    assert!(matches!(
        PvdeMojs::new(PvdeMojsParams {
            population_size: 3,
            ..Default::default()
        }),
        Err(MooError::PopulationTooSmall {
            needed: 4,
            got: 3,
            ..
        })
    ));
    assert!(matches!(
        JellyfishSearch::new(JellyfishParams {
            population_size: 1,
            ..Default::default()
        }),
        Err(MooError::PopulationTooSmall { needed: 2, .. })
    ));
    assert!(matches!(
        Mojs::new(MojsParams {
            population_size: 1,
            ..MojsParams::untuned()
        }),
        Err(MooError::PopulationTooSmall { .. })
    ));
    let e = PvdeMojs::new(PvdeMojsParams {
        cr: 1.5,
        ..Default::default()
    })
    .unwrap_err();
    assert!(e.to_string().contains("`cr` = 1.5"), "{e}");
    for bad in [
        PvdeMojsParams {
            jellyfish: JellyfishConstants {
                beta: -3.0,
                ..Default::default()
            },
            ..Default::default()
        },
        PvdeMojsParams {
            gamma: f64::NAN,
            ..Default::default()
        },
        PvdeMojsParams {
            archive_size: 0,
            ..Default::default()
        },
        PvdeMojsParams {
            f_start: 0.0,
            ..Default::default()
        },
        PvdeMojsParams {
            jellyfish: JellyfishConstants {
                eta: 4.5,
                ..Default::default()
            },
            ..Default::default()
        },
    ] {
        assert!(matches!(
            PvdeMojs::new(bad),
            Err(MooError::InvalidParameter { .. })
        ));
    }
    assert!(matches!(
        JellyfishSearch::new(JellyfishParams {
            jellyfish: JellyfishConstants {
                beta: -1.0,
                ..Default::default()
            },
            ..Default::default()
        }),
        Err(MooError::InvalidParameter { .. })
    ));
    assert!(matches!(
        Mojs::new(MojsParams {
            levy_beta: 3.0,
            ..MojsParams::untuned()
        }),
        Err(MooError::InvalidParameter { ref name, .. }) if name == "levy_beta"
    ));
    // JS refuses a multi-objective problem unless told how to scalarize
    let problem = Schaffer2::new(2);
    let e = Executor::new(
        &problem,
        JellyfishSearch::new(JellyfishParams::default()).unwrap(),
    )
    .run()
    .unwrap_err();
    assert!(e.to_string().contains("exactly one objective"), "{e}");
    let e = Executor::new(
        &problem,
        JellyfishSearch::new(JellyfishParams {
            scalarization: Scalarization::WeightedSum(vec![1.0]),
            ..Default::default()
        })
        .unwrap(),
    )
    .run()
    .unwrap_err();
    assert!(e.to_string().contains("one weight per objective"), "{e}");
    // PVDE-MOJS weights must match the objectives
    let e = Executor::new(
        &problem,
        PvdeMojs::new(PvdeMojsParams {
            weights: Some(vec![0.5; 3]),
            ..Default::default()
        })
        .unwrap(),
    )
    .run()
    .unwrap_err();
    assert!(e.to_string().contains("weights"), "{e}");
}

#[test]
fn both_mode_never_overruns_an_evaluation_budget() {
    let problem = Schaffer2::new(3);
    let p = PvdeMojsParams {
        population_size: 20,
        archive_size: 20,
        de_mode: DeMode::Both,
        ..Default::default()
    };
    let alg = PvdeMojs::new(p).unwrap();
    assert_eq!(alg.evaluations_per_iteration(), 40);
    let r = Executor::new(&problem, alg)
        .termination(Termination::MaxEvaluations(1000))
        .run()
        .unwrap();
    // T = ⌈(1000 − 20)/40⌉ = 25 iterations of 20..40 evaluations; the run
    // ends after T iterations or when the budget is spent, whichever first
    assert_eq!(r.max_iterations, 25);
    assert!(r.iterations <= 25);
    assert!(r.evaluations <= 1000);
    assert!(r.iterations == 25 || r.evaluations == 1000);
    assert!(
        r.evaluations > 20 + r.iterations * 20,
        "active motion never evaluated twice"
    );
}

#[test]
fn parameters_are_reported_for_manifests() {
    let names = |alg: &dyn Algorithm| -> Vec<String> {
        let p = alg.parameters();
        p.as_object()
            .expect("parameters are a JSON object")
            .keys()
            .cloned()
            .collect()
    };
    let pvde = PvdeMojs::new(PvdeMojsParams::default()).unwrap();
    let n = names(&pvde);
    for key in [
        "population_size",
        "archive_size",
        "beta",
        "gamma",
        "cr",
        "de_mode",
        "leader",
    ] {
        assert!(n.iter().any(|k| k == key), "missing {key}");
    }
    let mojs = Mojs::new(MojsParams::untuned()).unwrap();
    assert!(names(&mojs).iter().any(|k| k == "ngrid"));
    assert_eq!(mojs.name(), "mojs");
    let js = JellyfishSearch::new(JellyfishParams::default()).unwrap();
    assert!(names(&js).iter().any(|k| k == "gamma"));
    let defaults = PvdeMojsParams::default();
    assert_eq!(
        (
            defaults.population_size,
            defaults.archive_size,
            defaults.jellyfish.beta,
            defaults.gamma
        ),
        (100, 100, 3.0, 0.1)
    );
    assert_eq!(
        (defaults.jellyfish.c0, defaults.jellyfish.eta, defaults.cr),
        (0.5, 4.0, 0.9)
    );
    // the shared jellyfish constants are one struct, with one default and one check
    assert_eq!(defaults.jellyfish, MojsParams::untuned().jellyfish);
    assert_eq!(defaults.jellyfish, JellyfishParams::default().jellyfish);
    // typed values, not strings: numbers stay numbers, enums are snake_case names
    let report = pvde.parameters();
    assert_eq!(report["beta"], 3.0);
    assert_eq!(report["de_mode"], "replace_active");
    assert_eq!(report["initial_replacements"], 0);
    assert_eq!(defaults.resample_cap(), 1000);
    let untuned = MojsParams::untuned();
    assert_eq!(
        (untuned.attraction, untuned.mutation_rate, untuned.ngrid),
        (1.0, None, 20)
    );
    assert_eq!(untuned.archive_capacity(), 100);
    let tuned = MojsParams::tuned();
    assert_eq!((tuned.attraction, tuned.mutation_rate), (0.5, Some(0.15)));
}
