//! Where a fleet plan's time goes (issue #5's speed goal; spec `uav-model.md` §6): the bundled
//! `paper-run-1` scenario (2 UAVs, PVDE-MOJS N = 100, 50 iterations, firepath model) planned
//! with [`planner::fleet::plan_fleet`] on 1 and 2 evaluation threads (DEM loading and output
//! excluded), then, single-threaded, the split between path evaluations and the algorithm's own
//! work (ask/tell, archive truncation, cloning, RNG streams), and finally the 2-thread speed-up
//! of [`moo::executor::evaluate_batch`] on a batch of 100 paths.
//!
//! Figures are minima over repetitions (the least-disturbed run on a shared machine) with
//! medians beside them, plus this process's CPU time per plan.
//!
//! Run: `cargo run --release -p planner --example fleet_timing -- --dem /work/shared/data/ChrismasTerrain.tif`
//! Options: `--reps K` (default 7).

use moo::{Evaluation, Executor, Problem};
use planner::fleet::{algorithm_for, choose_by_rule, plan_fleet, uav_seed, FleetOptions};
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;
use uav::scenario::{LoadOptions, Scenario};
use uav::PathProblem;

/// A problem that adds the wall time of each evaluation to a counter (used single-threaded,
/// so the sum is the evaluation share of the run).
struct Timed<'a> {
    inner: &'a PathProblem,
    nanos: AtomicU64,
}

impl Problem for Timed<'_> {
    fn name(&self) -> &str {
        self.inner.name()
    }
    fn n_obj(&self) -> usize {
        self.inner.n_obj()
    }
    fn bounds(&self) -> &moo::Bounds {
        self.inner.bounds()
    }
    fn evaluate(&self, x: &[f64], out: &mut Evaluation) {
        let t0 = Instant::now();
        self.inner.evaluate(x, out);
        self.nanos
            .fetch_add(t0.elapsed().as_nanos() as u64, Ordering::Relaxed);
    }
    fn constraint_names(&self) -> &[String] {
        self.inner.constraint_names()
    }
}

fn stats(v: &mut [f64]) -> (f64, f64) {
    v.sort_by(f64::total_cmp);
    (v[0], v[v.len() / 2])
}

fn main() -> Result<(), String> {
    let mut dem = None;
    let mut reps = 7usize;
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        match flag.as_str() {
            "--dem" => dem = it.next(),
            "--reps" => {
                reps = it
                    .next()
                    .ok_or("--reps needs a value")?
                    .parse()
                    .map_err(|e| format!("--reps: {e}"))?
            }
            other => return Err(format!("unknown argument `{other}`")),
        }
    }
    let mut options = LoadOptions::from_env();
    if let Some(d) = dem {
        options = options.with_dem(d);
    }
    let scenario = Scenario::bundled_with("paper-run-1", &options).map_err(|e| e.to_string())?;
    let fleet_options = FleetOptions::from_scenario(&scenario);
    println!(
        "paper-run-1: {} UAVs, {} N = {}, {:?}",
        scenario.uavs.len(),
        scenario.optimizer.algorithm,
        scenario.optimizer.population,
        fleet_options.termination
    );

    // 1. Whole fleet plans, 1 and 2 threads.
    let mut reference = None;
    for threads in [1usize, 2] {
        let opts = FleetOptions {
            threads: Some(threads),
            ..fleet_options.clone()
        };
        let (mut wall, mut cpu) = (Vec::new(), Vec::new());
        for _ in 0..reps + 1 {
            let c0 = cpu_time::ProcessTime::now();
            let t0 = Instant::now();
            let plan = plan_fleet(
                &scenario,
                |_, _| algorithm_for(&scenario),
                choose_by_rule(pareto::decision::DecisionRule::Weighted),
                &opts,
                &mut [],
            )
            .map_err(|e| e.to_string())?;
            wall.push(t0.elapsed().as_secs_f64() * 1e3);
            cpu.push(c0.elapsed().as_secs_f64() * 1e3);
            let chosen: Vec<Vec<f64>> = plan.uavs.iter().map(|u| u.chosen.x.clone()).collect();
            let evals: usize = plan.uavs.iter().map(|u| u.run.evaluations).sum();
            match &reference {
                None => {
                    println!("evaluations per plan: {evals}");
                    reference = Some(chosen);
                }
                Some(r) => {
                    if *r != chosen {
                        return Err("the plan changed between repetitions".into());
                    }
                }
            }
        }
        // The first run warms caches and the allocator; it is not counted.
        let (wmin, wmed) = stats(&mut wall[1..]);
        let (cmin, cmed) = stats(&mut cpu[1..]);
        println!(
            "plan_fleet, {threads} thread(s): wall min {wmin:.2} ms (median {wmed:.2}), \
             process CPU min {cmin:.2} ms (median {cmed:.2}), {reps} reps"
        );
    }

    // 2. Evaluation vs the algorithm's own work, single-threaded, UAV by UAV as plan_fleet does.
    let plan = plan_fleet(
        &scenario,
        |_, _| algorithm_for(&scenario),
        choose_by_rule(pareto::decision::DecisionRule::Weighted),
        &FleetOptions {
            threads: Some(1),
            ..fleet_options.clone()
        },
        &mut [],
    )
    .map_err(|e| e.to_string())?;
    // A fingerprint of every bit of the result (Pareto sets' variables, objectives and
    // constraint amounts, the chosen members): equal fingerprints before and after an
    // optimization of the evaluator show it changed no result.
    let mut fnv = 0xcbf2_9ce4_8422_2325u64;
    let mut eat = |v: f64| {
        for b in v.to_bits().to_le_bytes() {
            fnv = (fnv ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3);
        }
    };
    for u in &plan.uavs {
        for s in &u.run.pareto_set {
            s.x.iter()
                .chain(&s.objectives)
                .chain(&s.constraints)
                .for_each(|&v| eat(v));
        }
        eat(u.chosen_index as f64);
    }
    println!("result fingerprint (FNV-1a of all Pareto-set bits): {fnv:016x}");
    let mut earlier = Vec::new();
    let mut batch = Vec::new();
    for (k, uav) in scenario.uavs.iter().enumerate() {
        let problem = PathProblem::new(
            scenario.path_config(uav, earlier.clone()),
            scenario.dem.clone(),
        )
        .map_err(|e| e.to_string())?;
        let (mut total, mut eval) = (Vec::new(), Vec::new());
        let mut evaluations = 0;
        for _ in 0..reps {
            let timed = Timed {
                inner: &problem,
                nanos: AtomicU64::new(0),
            };
            let t0 = Instant::now();
            let run = Executor::new(&timed, algorithm_for(&scenario).map_err(|e| e.to_string())?)
                .seed(uav_seed(fleet_options.seed, k))
                .termination(fleet_options.termination.clone())
                .threads(Some(1))
                .run()
                .map_err(|e| e.to_string())?;
            total.push(t0.elapsed().as_secs_f64() * 1e3);
            eval.push(timed.nanos.load(Ordering::Relaxed) as f64 / 1e6);
            evaluations = run.evaluations;
            if k == 0 && batch.is_empty() {
                batch = run.population.iter().map(|s| s.x.clone()).collect();
            }
        }
        let (tmin, _) = stats(&mut total);
        let (emin, _) = stats(&mut eval);
        println!(
            "{}: 1 thread, {evaluations} evaluations: run min {tmin:.2} ms, evaluations min \
             {emin:.2} ms ({:.2} µs each), rest (algorithm + executor) ≈ {:.2} ms",
            uav.id,
            emin * 1e3 / evaluations as f64,
            tmin - emin
        );
        earlier.push(plan.uavs[k].path.clone());
    }

    // 3. evaluate_batch speed-up, 1 vs 2 threads, 100 paths of UAV 1's final population.
    let problem = PathProblem::new(
        scenario.path_config(&scenario.uavs[0], Vec::new()),
        scenario.dem.clone(),
    )
    .map_err(|e| e.to_string())?;
    let batch: Vec<Vec<f64>> = batch.into_iter().cycle().take(100).collect();
    let mut per_batch = Vec::new();
    for threads in [1usize, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .map_err(|e| e.to_string())?;
        let mut v = Vec::new();
        for _ in 0..(20 * reps) {
            let b = batch.clone();
            let t0 = Instant::now();
            let out = pool
                .install(|| moo::executor::evaluate_batch(&problem, b))
                .map_err(|e| e.to_string())?;
            v.push(t0.elapsed().as_secs_f64() * 1e6);
            std::hint::black_box(out);
        }
        let (min, med) = stats(&mut v);
        println!(
            "evaluate_batch(100 paths), {threads} thread(s): min {min:.1} µs (median {med:.1})"
        );
        per_batch.push((min, med));
    }
    println!(
        "2-thread speed-up of evaluate_batch: {:.2}× on minima, {:.2}× on medians",
        per_batch[0].0 / per_batch[1].0,
        per_batch[0].1 / per_batch[1].1
    );
    Ok(())
}
