//! Small built-in problems for examples, doctests and engine tests
//! (the CEC2009/ZDT/DTLZ suites live in the `benchmarks` crate).

use crate::problem::{Bounds, Evaluation, Problem};

/// Schaffer's two-objective problem generalised to `n` variables in
/// `[-5, 5]`: `f1 = Σ x²`, `f2 = Σ (x − 2)²`. Pareto set: `x_d = s ∈ [0, 2]`.
#[derive(Debug, Clone)]
pub struct Schaffer2 {
    bounds: Bounds,
}

impl Schaffer2 {
    /// `n` decision variables (n ≥ 1).
    pub fn new(n: usize) -> Self {
        Self {
            bounds: Bounds::uniform(n, -5.0, 5.0).expect("constant bounds are valid"),
        }
    }
}

impl Problem for Schaffer2 {
    fn name(&self) -> &str {
        "schaffer2"
    }
    fn n_obj(&self) -> usize {
        2
    }
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn evaluate(&self, x: &[f64], out: &mut Evaluation) {
        out.objectives[0] = x.iter().map(|v| v * v).sum();
        out.objectives[1] = x.iter().map(|v| (v - 2.0) * (v - 2.0)).sum();
    }
}

/// Binh and Korn's constrained problem (Binh & Korn 1997): two variables,
/// two objectives, two constraint groups.
#[derive(Debug, Clone)]
pub struct BinhKorn {
    bounds: Bounds,
    names: Vec<String>,
}

impl Default for BinhKorn {
    fn default() -> Self {
        Self::new()
    }
}

impl BinhKorn {
    /// `x1 ∈ [0, 5]`, `x2 ∈ [0, 3]`.
    pub fn new() -> Self {
        Self {
            bounds: Bounds::new(vec![0.0, 0.0], vec![5.0, 3.0]).expect("constant bounds are valid"),
            names: vec!["circle".into(), "outside".into()],
        }
    }
}

impl Problem for BinhKorn {
    fn name(&self) -> &str {
        "binh-korn"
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
        let (a, b) = (x[0], x[1]);
        out.objectives[0] = 4.0 * a * a + 4.0 * b * b;
        out.objectives[1] = (a - 5.0).powi(2) + (b - 5.0).powi(2);
        // g1: (x1 − 5)² + x2² ≤ 25; g2: (x1 − 8)² + (x2 + 3)² ≥ 7.7
        out.constraints[0] = ((a - 5.0).powi(2) + b * b - 25.0).max(0.0);
        out.constraints[1] = (7.7 - (a - 8.0).powi(2) - (b + 3.0).powi(2)).max(0.0);
    }
}
