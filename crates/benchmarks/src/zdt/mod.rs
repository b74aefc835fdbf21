//! The ZDT two-objective problems (E. Zitzler, K. Deb, L. Thiele,
//! "Comparison of multiobjective evolutionary algorithms: empirical
//! results", Evolutionary Computation 8(2):173–195, 2000).
//!
//! Every problem has the form `f1 = f1(x1)`, `f2 = g(x2..xn)·h(f1, g)`;
//! the Pareto set is `g = 1` (`x2 = … = xn = 0`). ZDT5 is binary-coded and
//! not included. One file per problem holds `g`, `h` and its front sample.
//!
//! # Reference fronts
//!
//! `reference_front(n)` gives exactly `n` points (`n = 0`: none). ZDT1,
//! ZDT2 and ZDT4 take `f1 = i/(n − 1)`; ZDT6 takes `f1` evenly spaced over
//! `[f1_min, 1]`; ZDT3 spreads the points over its five disconnected pieces
//! (see `zdt3`). [`ZdtId::natural_front_size`] is 1000.

mod zdt1;
mod zdt2;
mod zdt3;
mod zdt4;
mod zdt6;

use moo::{Bounds, Evaluation, Problem};

use crate::BenchmarkError;

pub use zdt3::zdt3_front_pieces;
pub use zdt6::zdt6_f1_min;

/// Which ZDT problem.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ZdtId {
    /// Convex front `f2 = 1 − √f1`.
    Zdt1,
    /// Concave front `f2 = 1 − f1²`.
    Zdt2,
    /// Five disconnected pieces of `1 − √f1 − f1 sin(10πf1)`.
    Zdt3,
    /// ZDT1's front behind 21⁹ local fronts (Rastrigin-like `g`).
    Zdt4,
    /// Concave, non-uniform front `f2 = 1 − f1²`, `f1 ≥ 0.2808`.
    Zdt6,
}

impl ZdtId {
    /// The five problems in order.
    pub const ALL: [ZdtId; 5] = [
        ZdtId::Zdt1,
        ZdtId::Zdt2,
        ZdtId::Zdt3,
        ZdtId::Zdt4,
        ZdtId::Zdt6,
    ];

    /// `"ZDT1"`, `"ZDT2"`, `"ZDT3"`, `"ZDT4"`, `"ZDT6"`.
    pub fn name(self) -> &'static str {
        match self {
            ZdtId::Zdt1 => "ZDT1",
            ZdtId::Zdt2 => "ZDT2",
            ZdtId::Zdt3 => "ZDT3",
            ZdtId::Zdt4 => "ZDT4",
            ZdtId::Zdt6 => "ZDT6",
        }
    }

    /// The problem with this name (case-insensitive), if any.
    pub fn from_name(name: &str) -> Option<ZdtId> {
        ZdtId::ALL
            .into_iter()
            .find(|id| id.name().eq_ignore_ascii_case(name))
    }

    /// The usual dimension: 30 for ZDT1–ZDT3, 10 for ZDT4 and ZDT6.
    pub fn default_n_var(self) -> usize {
        match self {
            ZdtId::Zdt4 | ZdtId::Zdt6 => 10,
            _ => 30,
        }
    }

    /// The smallest dimension: 2 (`g` needs at least one variable).
    pub fn min_n_var(self) -> usize {
        2
    }

    /// The `n` used for the standard front sample: 1000.
    pub fn natural_front_size(self) -> usize {
        1000
    }
}

/// One ZDT problem with a fixed number of variables. Box `[0, 1]^n`,
/// except ZDT4: `x1 ∈ [0, 1]`, `xj ∈ [−5, 5]`.
///
/// ```
/// use benchmarks::{Zdt, ZdtId};
/// use moo::{Evaluation, Problem};
/// let p = Zdt::new(ZdtId::Zdt1, 30).unwrap();
/// let mut x = vec![0.0; 30];
/// x[0] = 0.25;
/// let mut e = Evaluation::for_problem(&p);
/// p.evaluate(&x, &mut e);
/// assert_eq!(e.objectives, vec![0.25, 0.5]); // on the front f2 = 1 − √f1
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Zdt {
    id: ZdtId,
    bounds: Bounds,
}

impl Zdt {
    /// ZDT`id` with `n_var ≥ 2` variables.
    pub fn new(id: ZdtId, n_var: usize) -> Result<Self, BenchmarkError> {
        if n_var < id.min_n_var() {
            return Err(BenchmarkError::TooFewVariables {
                problem: id.name().to_string(),
                n_var,
                min: id.min_n_var(),
            });
        }
        let half_width = if id == ZdtId::Zdt4 { 5.0 } else { 0.0 };
        let lower = (0..n_var)
            .map(|d| if d == 0 { 0.0 } else { -half_width })
            .collect();
        let upper = (0..n_var)
            .map(|d| {
                if d == 0 || id != ZdtId::Zdt4 {
                    1.0
                } else {
                    half_width
                }
            })
            .collect();
        let bounds = Bounds::new(lower, upper).expect("ZDT boxes are finite and ordered");
        Ok(Self { id, bounds })
    }

    /// ZDT`id` at its usual dimension ([`ZdtId::default_n_var`]).
    pub fn standard(id: ZdtId) -> Self {
        Self::new(id, id.default_n_var()).expect("the usual dimension is valid")
    }

    /// Which ZDT problem this is.
    pub fn id(&self) -> ZdtId {
        self.id
    }
}

impl Problem for Zdt {
    fn name(&self) -> &str {
        self.id.name()
    }

    fn n_obj(&self) -> usize {
        2
    }

    fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    fn evaluate(&self, x: &[f64], out: &mut Evaluation) {
        let f = &mut out.objectives;
        match self.id {
            ZdtId::Zdt1 => zdt1::evaluate(x, f),
            ZdtId::Zdt2 => zdt2::evaluate(x, f),
            ZdtId::Zdt3 => zdt3::evaluate(x, f),
            ZdtId::Zdt4 => zdt4::evaluate(x, f),
            ZdtId::Zdt6 => zdt6::evaluate(x, f),
        }
    }

    fn reference_front(&self, n: usize) -> Option<Vec<Vec<f64>>> {
        Some(match self.id {
            ZdtId::Zdt1 | ZdtId::Zdt4 => zdt1::front(n),
            ZdtId::Zdt2 => zdt2::front(n),
            ZdtId::Zdt3 => zdt3::front(n),
            ZdtId::Zdt6 => zdt6::front(n),
        })
    }
}

/// `1 + 9 Σ_{i ≥ 2} xi / (n − 1)`, the `g` of ZDT1–ZDT3.
fn linear_g(x: &[f64]) -> f64 {
    let tail: f64 = x[1..].iter().sum();
    1.0 + 9.0 * tail / (x.len() - 1) as f64
}

/// `n` points `(f1, shape(f1))` with `f1` evenly spaced over `[start, 1]`.
fn curve_front(n: usize, start: f64, shape: impl Fn(f64) -> f64) -> Vec<Vec<f64>> {
    crate::sampling::linspace(start, 1.0, n)
        .into_iter()
        .map(|f1| vec![f1, shape(f1)])
        .collect()
}
