//! A UAV campaign problem (`uav:SCENARIO/UAV`, `lab::uav_problem`) served over stdin/stdout
//! for external optimizers (issue #13 goals: pymoo peers on the lab's own UAV problems, the
//! earlier UAVs frozen exactly as in a campaign). Used by `scripts/pymoo_uav_peers.py`; not
//! part of CI.
//!
//! ```text
//! cargo run --release -p lab --example uav_peer_problem -- uav:default/uav1 [none|line|graph]
//! ```
//!
//! Prints one JSON line first: `{"n_var", "n_obj", "constraints": [...], "lower": [...],
//! "upper": [...], "seeds": [[...], ...]}` (`seeds`: the problem's initial solutions for the
//! seeding mode, best first, as the executor would place them). Then reads batches: a line with the row count `k`, then `k` lines of
//! comma-separated decision vectors; answers `k` lines `f1,..,fM,g1,..,gK` (objectives, then
//! each constraint group's non-negative amount; 0 = satisfied). An empty line or EOF ends it.

use std::io::{BufRead, Write};

use moo::{Evaluation, Problem};

fn main() {
    if let Err(e) = real_main() {
        eprintln!("error: {e}");
        std::process::exit(2);
    }
}

fn real_main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let name = args
        .first()
        .ok_or("usage: uav_peer_problem uav:SCENARIO/UAV [none|line|graph]")?;
    let options = lab::uav_problem::UavOptions {
        dem: None,
        seeding: args.get(1).cloned(),
    };
    let built = lab::uav_problem::build(name, &options).map_err(|e| e.to_string())?;
    let problem = &built.problem;
    let bounds = problem.bounds();
    let n_var = problem.n_var();
    let header = serde_json::json!({
        "problem": name,
        "n_var": n_var,
        "n_obj": problem.n_obj(),
        "constraints": problem.constraint_names(),
        "lower": bounds.lower(),
        "upper": bounds.upper(),
        "seeds": problem.seeds(),
    });
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    writeln!(out, "{header}").map_err(|e| e.to_string())?;
    out.flush().map_err(|e| e.to_string())?;
    let stdin = std::io::stdin();
    let mut lines = stdin.lock().lines();
    let mut evaluation = Evaluation::new(problem.n_obj(), problem.constraint_names().len());
    while let Some(line) = lines.next() {
        let line = line.map_err(|e| e.to_string())?;
        let line = line.trim();
        if line.is_empty() {
            break;
        }
        let k: usize = line
            .parse()
            .map_err(|_| format!("expected a row count, got {line:?}"))?;
        // The whole batch is read before anything is written: a client that writes every row
        // before reading would otherwise deadlock on full pipes.
        let mut batch = Vec::with_capacity(k);
        for i in 0..k {
            let row = lines
                .next()
                .ok_or_else(|| format!("row {} of {k}: end of input", i + 1))?
                .map_err(|e| e.to_string())?;
            let x: Vec<f64> = row
                .split(',')
                .map(|v| v.trim().parse::<f64>())
                .collect::<Result<_, _>>()
                .map_err(|_| format!("row {} of {k}: not numbers: {row:?}", i + 1))?;
            if x.len() != n_var || x.iter().any(|v| !v.is_finite()) {
                return Err(format!(
                    "row {} of {k}: expected {n_var} finite values, got {}",
                    i + 1,
                    x.len()
                ));
            }
            batch.push(x);
        }
        for x in &batch {
            problem.evaluate(x, &mut evaluation);
            let fields: Vec<String> = evaluation
                .objectives
                .iter()
                .chain(&evaluation.constraints)
                .map(|v| format!("{v:?}"))
                .collect();
            writeln!(out, "{}", fields.join(",")).map_err(|e| e.to_string())?;
        }
        out.flush().map_err(|e| e.to_string())?;
    }
    Ok(())
}
