//! Oracle test of the SPSO parity cost model (spec `uav-model.md` §5) against every case that
//! the unmodified SPSO code produced under GNU Octave (`oracles/spso/`): decoded nodes, J1–J4
//! and the cost to 1e-9 relative, and infeasible (∞) exactly where the oracle says so.

use moo::{Evaluation, Problem};
use serde_json::Value;
use std::sync::{Arc, OnceLock};
use terrain::Dem;
use uav::{AltitudeBand, CostModel, PathConfig, PathProblem, PlanPoint, ScalarPathProblem, Threat};

/// The SPSO DEM, read once per test binary.
fn dem() -> Option<Arc<Dem>> {
    static DEM: OnceLock<Option<Arc<Dem>>> = OnceLock::new();
    DEM.get_or_init(|| {
        let path = testkit::shared_file("data/ChrismasTerrain.tif")?;
        Some(Arc::new(
            Dem::open(&path).expect("ChrismasTerrain.tif reads"),
        ))
    })
    .clone()
}

fn read_json(rel: &str) -> Option<Value> {
    let path = testkit::shared_file(rel)?;
    let text = std::fs::read_to_string(&path).expect("oracle file reads");
    Some(serde_json::from_str(&text).expect("oracle file is JSON"))
}

/// A number, or +∞ for the string `"inf"`.
fn num(v: &Value) -> f64 {
    match v {
        Value::String(s) if s == "inf" => f64::INFINITY,
        Value::Number(n) => n.as_f64().expect("f64"),
        other => panic!("expected a number or \"inf\", got {other}"),
    }
}

fn nums(v: &Value) -> Vec<f64> {
    v.as_array().expect("array").iter().map(num).collect()
}

fn close(what: &str, got: f64, want: f64) {
    if want.is_infinite() {
        assert!(got.is_infinite(), "{what}: got {got}, oracle says inf");
        return;
    }
    let tol = 1e-9 * want.abs().max(1e-300);
    assert!(
        (got - want).abs() <= tol.max(1e-12),
        "{what}: got {got:.17e}, oracle {want:.17e} (diff {:.3e})",
        got - want
    );
}

/// The parity configuration of an oracle file's `scenario` object.
fn parity_config(s: &Value) -> PathConfig {
    let start = nums(&s["start"]);
    let goal = nums(&s["goal"]);
    let threats = s["threats"]
        .as_array()
        .expect("threats")
        .iter()
        .map(|t| {
            let t = nums(t);
            Threat {
                x: t[0],
                y: t[1],
                radius_m: t[3],
                height_m: Some(t[2]),
            }
        })
        .collect();
    PathConfig {
        name: s["name"].as_str().expect("name").to_string(),
        cost_model: CostModel::SpsoParity,
        n_nodes: s["n"].as_u64().expect("n") as usize,
        band: AltitudeBand {
            h_min_m: num(&s["zmin"]),
            h_max_m: num(&s["zmax"]),
        },
        threats,
        ..PathConfig::new(
            PlanPoint::new(start[0], start[1], start[2]),
            PlanPoint::new(goal[0], goal[1], goal[2]),
        )
    }
}

/// Checks one case (either layout); returns whether it was feasible.
fn check_case(problem: &PathProblem, scalar: &ScalarPathProblem, id: &str, c: &Value) -> bool {
    let (r, psi, phi) = (nums(&c["r"]), nums(&c["psi"]), nums(&c["phi"]));
    let n = problem.encoding().n_nodes();
    assert_eq!(r.len(), n, "{id}: r length");
    let x: Vec<f64> = (0..n).flat_map(|j| [r[j], psi[j], phi[j]]).collect();
    let nodes = problem.decode(&x);
    let (ox, oy, oz) = (nums(&c["x"]), nums(&c["y"]), nums(&c["z_rel"]));
    for j in 0..n {
        close(&format!("{id} node {j} x"), nodes[j].x, ox[j]);
        close(&format!("{id} node {j} y"), nodes[j].y, oy[j]);
        close(&format!("{id} node {j} z_rel"), nodes[j].agl_m, oz[j]);
    }
    let detail = problem.evaluate_detailed(&x);
    let t = detail.spso.expect("parity terms");
    close(&format!("{id} J1"), t.j1, num(&c["J1"]));
    close(&format!("{id} J2"), t.j2, num(&c["J2"]));
    close(&format!("{id} J3"), t.j3, num(&c["J3"]));
    close(&format!("{id} J4"), t.j4, num(&c["J4"]));
    let cost = num(&c["cost"]);
    close(&format!("{id} cost"), t.cost, cost);
    let feasible = cost.is_finite();
    assert_eq!(t.cost_display() == "inf", !feasible, "{id}: report value");
    // The engine view: finite objectives, violation > 0 exactly on collision.
    let mut e = Evaluation::for_problem(problem);
    moo::problem::evaluate_checked(problem, &x, &mut e).expect("contract holds");
    assert_eq!(e.objectives[0], t.j1, "{id}: objective J1");
    assert_eq!(e.objectives[2], t.j3, "{id}: objective J3");
    assert_eq!(e.objectives[3], t.j4, "{id}: objective J4");
    assert_eq!(
        e.violation() > 0.0,
        !feasible,
        "{id}: violation {}",
        e.violation()
    );
    assert_eq!(detail.is_feasible(), feasible, "{id}: detailed feasibility");
    if feasible {
        assert_eq!(e.objectives[1], t.j2, "{id}: J2_fin = J2 when feasible");
        assert_eq!(t.scalar_cost, t.cost, "{id}: scalar = cost when feasible");
    } else {
        assert!(
            e.objectives[1].is_finite() && e.objectives[1] >= 10.0,
            "{id}: J2_fin"
        );
    }
    let mut s = Evaluation::for_problem(scalar);
    scalar.evaluate(&x, &mut s);
    assert_eq!(s.objectives[0], t.scalar_cost, "{id}: scalar objective");
    assert_eq!(s.constraints, e.constraints, "{id}: scalar constraints");
    feasible
}

fn run_file(file: &str, expected_cases: usize, expected_feasible: usize) {
    let Some(dem) = dem() else { return };
    let Some(doc) = read_json(&format!("oracles/spso/{file}")) else {
        return;
    };
    let s = &doc["scenario"];
    let problem = PathProblem::new(parity_config(s), Arc::clone(&dem)).expect("valid scenario");
    let scalar = ScalarPathProblem::new(PathProblem::new(parity_config(s), dem).unwrap());
    // Bounds and the mis-centred φ0 as SPSO computes them.
    close("phi0", problem.encoding().phi0_rad(), num(&s["phi0"]));
    let b = problem.bounds();
    let (r_b, psi_b, phi_b) = (
        nums(&s["bounds"]["r"]),
        nums(&s["bounds"]["psi"]),
        nums(&s["bounds"]["phi"]),
    );
    close("r_min", b.lower()[0], r_b[0]);
    close("r_max", b.upper()[0], r_b[1]);
    close("psi_min", b.lower()[1], psi_b[0]);
    close("psi_max", b.upper()[1], psi_b[1]);
    close("phi_min", b.lower()[2], phi_b[0]);
    close("phi_max", b.upper()[2], phi_b[1]);
    let cases = doc["cases"].as_array().expect("cases");
    assert_eq!(cases.len(), expected_cases, "{file}: case count");
    let mut feasible = 0;
    for c in cases {
        let id = c["id"].as_str().expect("id");
        feasible += usize::from(check_case(&problem, &scalar, id, c));
    }
    assert_eq!(feasible, expected_feasible, "{file}: feasible cases");
}

#[test]
fn spso_scenario_all_cases() {
    run_file("spso.json", 128, 30);
}

#[test]
fn paper_run1_uav1_all_cases() {
    run_file("paper-run1-uav1.json", 64, 21);
}

#[test]
fn paper_run1_uav2_all_cases() {
    run_file("paper-run1-uav2.json", 64, 21);
}

#[test]
fn paper_run3_uav1_all_cases() {
    run_file("paper-run3-uav1.json", 64, 20);
}

#[test]
fn spso_best_and_handmade_cases() {
    let Some(dem) = dem() else { return };
    let Some(spso) = read_json("oracles/spso/spso.json") else {
        return;
    };
    let Some(doc) = read_json("oracles/spso/spso-best-and-handmade.json") else {
        return;
    };
    let cfg = parity_config(&spso["scenario"]);
    let problem = PathProblem::new(cfg.clone(), Arc::clone(&dem)).unwrap();
    let scalar = ScalarPathProblem::new(PathProblem::new(cfg, dem).unwrap());
    let cases = doc["cases"].as_array().expect("cases");
    assert_eq!(cases.len(), 8);
    let mut feasible = 0;
    for c in cases {
        let name = c["name"].as_str().expect("name");
        let ok = check_case(&problem, &scalar, name, c);
        assert_eq!(ok, name.starts_with("octave_best"), "{name}: feasibility");
        feasible += usize::from(ok);
    }
    assert_eq!(feasible, 4);
}
