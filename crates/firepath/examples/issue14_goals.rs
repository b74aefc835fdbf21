//! Issue #14's goals, measured (a benchmark, not a timed test; `docs/results-uav.md`).
//!
//! For each scenario and its **first** UAV (no earlier UAVs, so its run is the same inside the
//! whole fleet), `--seeds` run seeds of: the default seeded `plan` (the scenario's algorithm and
//! budget, `seeding = graph`) and each `--algorithms` entry unseeded (`seeding = none`), all
//! through `planner::fleet::plan_fleet`. The normalised hypervolume (`pareto::indicators`, one
//! rule: ideal/nadir from the union of every run's feasible points of that scenario, reference
//! 1.1) of each run's feasible Pareto-set points; per arm the median; the ratio of the seeded
//! median to the best unseeded median; the Wilcoxon rank-sum p-value (`lab::stats::rank_sum`)
//! of seeded against that best arm. Also: the chosen path's feasibility, whether a seed
//! dominates the whole final front, and the seeding wall time against the run's.
//!
//! With `--spso DEM`: SPSO's own problem (`plan spso --algorithm js --evaluations 100500`,
//! parity model, refinement on as `plan`'s default), the median SPSO cost over the seeds,
//! against SPSO's best seed 4686, seeded and unseeded (seeds `--spso-from` onwards).
//!
//! `--extra-seeded nsga3,...` adds seeded arms beside the scenario's own algorithm (labelled
//! "extra", compared with the best unseeded arm on their own line); `--external DIR` adds the
//! fronts `scripts/pymoo_uav_peers.py --out DIR` wrote (`DIR/data/<algorithm>/uav_<scenario>+
//! <uav>/{FUN,CV}<run>.csv`) as unseeded arms, in the same union normalisation. "Front dominated
//! by a seed" counts the runs whose whole final front is dominated by one feasible seed: the
//! straight line or any graph-search path (computed for every arm, seeded or not).
//!
//! ```text
//! cargo run --release -p firepath --example issue14_goals -- \
//!     [--scenarios default,christmas-island] [--dem PATH] [--seeds 10] \
//!     [--algorithms pvde-mojs,mojs,mopso,nsga2] [--spso DEM] [--spso-seeds 10] [--threads N] \
//!     [--refine-step 0.05] [--spso-from 1] [--extra-seeded nsga3] [--external DIR]
//! ```

use std::time::Instant;

use moo::Solution;
use pareto::decision::DecisionRule;
use pareto::indicators::Normalization;
use planner::fleet::{algorithm_for, choose_by_rule, plan_fleet, FleetOptions, RefineOptions};
use uav::scenario::{LoadOptions, Scenario};
use uav::SeedingMode;

struct Args {
    scenarios: Vec<String>,
    dem: Option<String>,
    seeds: u64,
    algorithms: Vec<String>,
    spso: Option<String>,
    spso_seeds: u64,
    spso_from: u64,
    threads: Option<usize>,
    refine_step: f64,
    extra_seeded: Vec<String>,
    external: Option<String>,
}

fn parse_args() -> Result<Args, String> {
    let mut a = Args {
        scenarios: vec!["default".into(), "christmas-island".into()],
        dem: None,
        seeds: 10,
        algorithms: ["pvde-mojs", "mojs", "mopso", "nsga2"]
            .map(String::from)
            .to_vec(),
        spso: None,
        spso_seeds: 10,
        spso_from: 1,
        threads: None,
        refine_step: RefineOptions::DEFAULT_INITIAL_STEP,
        extra_seeded: Vec::new(),
        external: None,
    };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let mut value = || it.next().ok_or_else(|| format!("{flag}: expected a value"));
        let list = |v: String| v.split(',').map(String::from).collect::<Vec<_>>();
        let number = |v: String| v.parse::<u64>().map_err(|e| format!("{flag} {v}: {e}"));
        match flag.as_str() {
            "--scenarios" => a.scenarios = list(value()?),
            "--dem" => a.dem = Some(value()?),
            "--seeds" => a.seeds = number(value()?)?,
            "--algorithms" => a.algorithms = list(value()?),
            "--spso" => a.spso = Some(value()?),
            "--spso-seeds" => a.spso_seeds = number(value()?)?,
            "--spso-from" => a.spso_from = number(value()?)?,
            "--threads" => a.threads = Some(number(value()?)? as usize),
            "--extra-seeded" => a.extra_seeded = list(value()?),
            "--external" => a.external = Some(value()?),
            "--refine-step" => {
                let v = value()?;
                a.refine_step = v.parse().map_err(|e| format!("{flag} {v}: {e}"))?;
            }
            _ => return Err(format!("unknown argument {flag}")),
        }
    }
    Ok(a)
}

fn median(v: &[f64]) -> f64 {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let n = s.len();
    if n == 0 {
        f64::NAN
    } else if n % 2 == 1 {
        s[n / 2]
    } else {
        0.5 * (s[n / 2 - 1] + s[n / 2])
    }
}

/// One run of an arm on UAV 1.
struct RunPoints {
    feasible: Vec<Vec<f64>>,
    /// Every final Pareto-set member's objectives (feasible or not).
    front: Vec<Vec<f64>>,
    /// `None` for an external front (no chosen member).
    chosen_feasible: Option<bool>,
    seeding_s: f64,
    run_s: f64,
}

fn feasible_points(set: &[Solution]) -> Vec<Vec<f64>> {
    set.iter()
        .filter(|m| m.is_feasible())
        .map(|m| m.objectives.clone())
        .collect()
}

fn run_arm(
    s: &Scenario,
    algorithm: &str,
    seeding: SeedingMode,
    seed: u64,
    threads: Option<usize>,
) -> Result<RunPoints, String> {
    let mut s = s.clone();
    s.uavs.truncate(1);
    s.optimizer.algorithm = algorithm.to_string();
    s.optimizer.seeding = seeding;
    let options = FleetOptions {
        seed,
        threads,
        // The front does not depend on refinement (it runs after the run).
        refine: None,
        ..FleetOptions::from_scenario(&s)
    };
    let plan = plan_fleet(
        &s,
        |_, _| algorithm_for(&s),
        choose_by_rule(DecisionRule::Weighted),
        &options,
        &mut [],
    )
    .map_err(|e| e.to_string())?;
    let u = &plan.uavs[0];
    Ok(RunPoints {
        feasible: feasible_points(&u.run.pareto_set),
        front: u
            .run
            .pareto_set
            .iter()
            .map(|m| m.objectives.clone())
            .collect(),
        chosen_feasible: Some(u.is_feasible()),
        seeding_s: u.run.seeding_elapsed.as_secs_f64(),
        run_s: u.run.elapsed.as_secs_f64(),
    })
}

/// A feasible seed (straight line or graph path) that dominates every member of `front`.
fn dominated_by_a_seed(seeds: &[Vec<f64>], front: &[Vec<f64>]) -> bool {
    !front.is_empty()
        && seeds
            .iter()
            .any(|e| front.iter().all(|f| moo::dominance::dominates(e, f)))
}

fn read_rows(path: &std::path::Path) -> Result<Vec<Vec<f64>>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    text.lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            l.split(',')
                .map(|v| {
                    v.trim()
                        .parse::<f64>()
                        .map_err(|e| format!("{}: {v:?}: {e}", path.display()))
                })
                .collect()
        })
        .collect()
}

/// External fronts (`scripts/pymoo_uav_peers.py`'s `DIR/data/<algorithm>/uav_<name>+<uav>/
/// {FUN,CV}<run>.csv`): one arm per algorithm folder holding this problem, runs in order.
fn external_arms(
    dir: &str,
    name: &str,
    uav: &str,
) -> Result<Vec<(String, Vec<RunPoints>)>, String> {
    let data = std::path::Path::new(dir).join("data");
    let mut algorithms: Vec<_> = std::fs::read_dir(&data)
        .map_err(|e| format!("{}: {e}", data.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_dir())
        .collect();
    algorithms.sort();
    let mut arms = Vec::new();
    for a in algorithms {
        let folder = a.join(format!("uav_{name}+{uav}"));
        let mut runs = Vec::new();
        for r in 0.. {
            let fun = folder.join(format!("FUN{r}.csv"));
            if !fun.exists() {
                break;
            }
            let f = read_rows(&fun)?;
            let cv = read_rows(&folder.join(format!("CV{r}.csv")))?;
            if cv.len() != f.len() {
                return Err(format!(
                    "{}: {} rows, CV has {}",
                    fun.display(),
                    f.len(),
                    cv.len()
                ));
            }
            let feasible = f
                .iter()
                .zip(&cv)
                .filter(|(_, c)| c.first().is_some_and(|v| *v <= 0.0))
                .map(|(x, _)| x.clone())
                .collect();
            runs.push(RunPoints {
                feasible,
                front: f,
                chosen_feasible: None,
                seeding_s: 0.0,
                run_s: 0.0,
            });
        }
        if !runs.is_empty() {
            let label = a
                .file_name()
                .map_or(String::new(), |n| n.to_string_lossy().into_owned());
            arms.push((label, runs));
        }
    }
    Ok(arms)
}

fn scenario_goal(args: &Args, name: &str) -> Result<(), String> {
    let mut options = LoadOptions::default();
    if let Some(d) = &args.dem {
        options = options.with_dem(std::path::PathBuf::from(d));
    }
    let s = Scenario::resolve_with(name, &options).map_err(|e| e.to_string())?;
    let default_algorithm = s.optimizer.algorithm.clone();
    let mut arms: Vec<(String, SeedingMode)> =
        vec![(default_algorithm.clone(), SeedingMode::Graph)];
    // Extra seeded rows (labelled "graph (extra)"), not counted as the default nor as unseeded.
    let extra: Vec<(String, SeedingMode)> = args
        .extra_seeded
        .iter()
        .filter(|a| **a != default_algorithm)
        .map(|a| (a.clone(), SeedingMode::Graph))
        .collect();
    let n_extra = extra.len();
    arms.extend(extra);
    arms.extend(
        args.algorithms
            .iter()
            .map(|a| (a.clone(), SeedingMode::None)),
    );
    let started = Instant::now();
    let mut runs: Vec<Vec<RunPoints>> = Vec::new();
    for (algorithm, seeding) in &arms {
        let mut r = Vec::new();
        for seed in 1..=args.seeds {
            r.push(run_arm(&s, algorithm, *seeding, seed, args.threads)?);
        }
        runs.push(r);
    }
    let mut labels: Vec<(String, String)> = arms
        .iter()
        .enumerate()
        .map(|(k, (a, m))| {
            let tag = if (1..=n_extra).contains(&k) {
                " (extra)"
            } else {
                ""
            };
            (a.clone(), format!("{}{tag}", m.name()))
        })
        .collect();
    if let Some(dir) = &args.external {
        for (label, r) in external_arms(dir, name, &s.uavs[0].id)? {
            labels.push((label, "none (external)".to_string()));
            runs.push(r);
        }
    }
    // The straight line and every graph path, as objective vectors (feasible ones only).
    let first = uav::scenario::report::problem_for(&s, &s.uavs[0]).map_err(|e| e.to_string())?;
    let mut seed_points = Vec::new();
    for mode in [SeedingMode::Line, SeedingMode::Graph] {
        for x in uav::seeding::seeds_for(&first, mode).0 {
            let e = first.evaluate_detailed(&x);
            if e.is_feasible() {
                seed_points.push(e.objectives);
            }
        }
    }
    let union: Vec<Vec<f64>> = runs
        .iter()
        .flatten()
        .flat_map(|r| r.feasible.iter().cloned())
        .collect();
    println!(
        "\n### {name} / {} ({:?}, N = {}, {} seeds; {:.0} s)\n",
        s.uavs[0].id,
        s.optimizer.budget,
        s.optimizer.population,
        args.seeds,
        started.elapsed().as_secs_f64()
    );
    let Some(norm) = Normalization::of(&union) else {
        println!("no feasible point in any run: no hypervolume");
        return Ok(());
    };
    let hv: Vec<Vec<f64>> = runs
        .iter()
        .map(|arm| arm.iter().map(|r| norm.hypervolume(&r.feasible)).collect())
        .collect();
    println!(
        "| arm | seeding | median HV | min HV | max HV | chosen feasible | front dominated by a \
         seed | seeding / run wall |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    for (k, (algorithm, seeding)) in labels.iter().enumerate() {
        let v = &hv[k];
        let (lo, hi) = v
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                (a.min(x), b.max(x))
            });
        let seeding_s: f64 = runs[k].iter().map(|r| r.seeding_s).sum();
        let run_s: f64 = runs[k].iter().map(|r| r.run_s).sum();
        let chosen = if runs[k].iter().all(|r| r.chosen_feasible.is_some()) {
            format!(
                "{}/{}",
                runs[k]
                    .iter()
                    .filter(|r| r.chosen_feasible == Some(true))
                    .count(),
                runs[k].len()
            )
        } else {
            format!(
                "front feasible {}/{}",
                runs[k].iter().filter(|r| !r.feasible.is_empty()).count(),
                runs[k].len()
            )
        };
        let share = if run_s > 0.0 {
            format!("{:.2} %", 100.0 * seeding_s / run_s)
        } else {
            "-".to_string()
        };
        println!(
            "| {algorithm} | {seeding} | {:.4} | {lo:.4} | {hi:.4} | {chosen} | {} | {share} |",
            median(v),
            runs[k]
                .iter()
                .filter(|r| dominated_by_a_seed(&seed_points, &r.front))
                .count(),
        );
    }
    let (best, best_median) = (1 + n_extra..labels.len())
        .map(|k| (k, median(&hv[k])))
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap_or((0, f64::NAN));
    let seeded = median(&hv[0]);
    let p = lab::stats::rank_sum(&hv[0], &hv[best]).map_or(f64::NAN, |r| r.p_value);
    println!(
        "\nseeded median {seeded:.4} / best unseeded median {best_median:.4} ({}) = {:.2}× \
         (goal ≥ 1.5×); Wilcoxon rank-sum p = {p:.2e}",
        labels[best].0,
        seeded / best_median
    );
    for k in 1..=n_extra {
        let m = median(&hv[k]);
        let p = lab::stats::rank_sum(&hv[k], &hv[best]).map_or(f64::NAN, |r| r.p_value);
        println!(
            "extra seeded {}: median {m:.4} / best unseeded median {best_median:.4} = {:.2}×; \
             Wilcoxon rank-sum p = {p:.2e}",
            labels[k].0,
            m / best_median
        );
    }
    Ok(())
}

fn spso_goal(args: &Args, dem: &str) -> Result<(), String> {
    let options = LoadOptions::default().with_dem(std::path::PathBuf::from(dem));
    let base = Scenario::resolve_with("spso", &options).map_err(|e| e.to_string())?;
    println!(
        "\n### spso (js, 100500 evaluations, parity cost model, seeds {}-{}, refinement's first \
         step {} of each range)\n",
        args.spso_from,
        args.spso_from + args.spso_seeds - 1,
        args.refine_step
    );
    println!(
        "| seeding | median cost (refined) | best | worst | median cost before refine | ≤ 4686 |"
    );
    println!("|---|---|---|---|---|---|");
    for seeding in [SeedingMode::Graph, SeedingMode::None] {
        let mut s = base.clone();
        s.optimizer.algorithm = "js".to_string();
        s.optimizer.seeding = seeding;
        s.optimizer.budget = uav::scenario::OptimizerBudget::Evaluations(100_500);
        let (mut after, mut before) = (Vec::new(), Vec::new());
        for seed in args.spso_from..args.spso_from + args.spso_seeds {
            let o = FleetOptions {
                seed,
                threads: args.threads,
                refine: Some(RefineOptions {
                    share: uav::scenario::OptimizerSettings::DEFAULT_REFINE_SHARE,
                    initial_step: args.refine_step,
                }),
                ..FleetOptions::from_scenario(&s)
            };
            let plan = plan_fleet(
                &s,
                |_, _| algorithm_for(&s),
                choose_by_rule(DecisionRule::Weighted),
                &o,
                &mut [],
            )
            .map_err(|e| e.to_string())?;
            let u = &plan.uavs[0];
            let cost = |e: &uav::PathEvaluation| e.spso.map_or(f64::NAN, |t| t.cost);
            after.push(cost(&u.evaluation));
            before.push(cost(&u.problem.evaluate_detailed(&u.chosen.x)));
        }
        let lo = after.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = after.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        println!(
            "| {} | {:.1} | {lo:.1} | {hi:.1} | {:.1} | {} |",
            seeding.name(),
            median(&after),
            median(&before),
            if median(&after) <= 4686.0 {
                "yes"
            } else {
                "no"
            }
        );
    }
    Ok(())
}

fn main() {
    let args = match parse_args() {
        Ok(a) => a,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(2);
        }
    };
    for name in &args.scenarios {
        if let Err(e) = scenario_goal(&args, name) {
            eprintln!("error: {name}: {e}");
            std::process::exit(1);
        }
    }
    if let Some(dem) = &args.spso {
        if let Err(e) = spso_goal(&args, dem) {
            eprintln!("error: spso: {e}");
            std::process::exit(1);
        }
    }
}
