//! The CEC 2009 unconstrained test problems UF1–UF10.
//!
//! Q. Zhang, A. Zhou, S. Zhao, P. N. Suganthan, W. Liu, S. Tiwari,
//! "Multiobjective optimization test instances for the CEC 2009 special
//! session and competition", Tech. Rep. CES-487, University of Essex, 2009
//! (`algorithms.md` §6.6). One file per problem holds its objective function
//! and its analytic Pareto-front sample.
//!
//! Index sets follow the report with 1-based variable indices `j`: for the
//! two-objective problems `J1 = {j odd, 3 ≤ j ≤ n}` and
//! `J2 = {j even, 2 ≤ j ≤ n}`; for UF8–UF10 `J1 = {j ≥ 3 : j ≡ 1 mod 3}`,
//! `J2 = {j ≡ 2 mod 3}`, `J3 = {j ≡ 0 mod 3}`. Every set must be non-empty,
//! hence `n ≥ 3` (UF1–UF7) and `n ≥ 5` (UF8–UF10).
//!
//! Operations are written in the order of the report's reference C code
//! (`2·sum/|J|`, `jπ/n`); on the 800 cases of `shared/oracles/uf/` the
//! values equal pygmo's `cec2009` bit for bit.
//!
//! # Reference fronts
//!
//! `reference_front(n)` reproduces `shared/data/pf/UF*.csv` row for row when
//! `n` is the file's row count ([`UfId::natural_front_size`]). Other `n`:
//! - UF1–UF4, UF7: exactly `n` points, `f1 = i/(n − 1)`, `i = 0..n`.
//! - UF5: the front is 21 isolated points; every `n ≥ 1` gives all 21.
//! - UF6: exactly `n` points: `⌊n/3⌋` copies of `(0, 1)`, then
//!   `linspace(1/4, 1/2, ⌊n/3⌋)` and `linspace(3/4, 1, n − 2⌊n/3⌋)`.
//! - UF8–UF10: the `s × s` grid with `s = ⌊√n⌋`, so `s²` points.
//! - `n = 0` gives an empty front for every problem.

mod uf1;
mod uf10;
mod uf2;
mod uf3;
mod uf4;
mod uf5;
mod uf6;
mod uf7;
mod uf8;
mod uf9;

use moo::{Bounds, Evaluation, Problem};

use crate::BenchmarkError;

/// Which of the ten UF problems.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum UfId {
    /// UF1: convex front `f2 = 1 − √f1`.
    Uf1,
    /// UF2: as UF1 with a curved Pareto set.
    Uf2,
    /// UF3: `[0, 1]^n`, multimodal (cosine product).
    Uf3,
    /// UF4: concave front `f2 = 1 − f1²`.
    Uf4,
    /// UF5: 21 isolated Pareto points.
    Uf5,
    /// UF6: disconnected linear front.
    Uf6,
    /// UF7: linear front `f2 = 1 − f1`.
    Uf7,
    /// UF8: three objectives, spherical front.
    Uf8,
    /// UF9: three objectives, disconnected planar front.
    Uf9,
    /// UF10: three objectives, spherical front, multimodal.
    Uf10,
}

impl UfId {
    /// All ten problems in order.
    pub const ALL: [UfId; 10] = [
        UfId::Uf1,
        UfId::Uf2,
        UfId::Uf3,
        UfId::Uf4,
        UfId::Uf5,
        UfId::Uf6,
        UfId::Uf7,
        UfId::Uf8,
        UfId::Uf9,
        UfId::Uf10,
    ];

    /// The CEC 2009 competition dimension.
    pub const DEFAULT_N_VAR: usize = 30;

    /// `"UF1"` … `"UF10"`.
    pub fn name(self) -> &'static str {
        match self {
            UfId::Uf1 => "UF1",
            UfId::Uf2 => "UF2",
            UfId::Uf3 => "UF3",
            UfId::Uf4 => "UF4",
            UfId::Uf5 => "UF5",
            UfId::Uf6 => "UF6",
            UfId::Uf7 => "UF7",
            UfId::Uf8 => "UF8",
            UfId::Uf9 => "UF9",
            UfId::Uf10 => "UF10",
        }
    }

    /// The problem with this name (case-insensitive), if any.
    pub fn from_name(name: &str) -> Option<UfId> {
        UfId::ALL
            .into_iter()
            .find(|id| id.name().eq_ignore_ascii_case(name))
    }

    /// 2 for UF1–UF7, 3 for UF8–UF10.
    pub fn n_obj(self) -> usize {
        if self.is_three_objective() {
            3
        } else {
            2
        }
    }

    /// The smallest `n` for which every index set is non-empty.
    pub fn min_n_var(self) -> usize {
        if self.is_three_objective() {
            5
        } else {
            3
        }
    }

    /// Row count of `shared/data/pf/<name>.csv`: 1000 for the
    /// two-objective problems, 21 for UF5, 10000 for UF8–UF10.
    pub fn natural_front_size(self) -> usize {
        match self {
            UfId::Uf5 => 21,
            id if id.is_three_objective() => 10_000,
            _ => 1000,
        }
    }

    fn is_three_objective(self) -> bool {
        matches!(self, UfId::Uf8 | UfId::Uf9 | UfId::Uf10)
    }

    /// The official box: UF3 `[0, 1]^n`; UF1, UF2, UF5–UF7 `x1 ∈ [0, 1]`,
    /// `xj ∈ [−1, 1]`; UF4 `x1 ∈ [0, 1]`, `xj ∈ [−2, 2]`; UF8–UF10
    /// `x1, x2 ∈ [0, 1]`, `xj ∈ [−2, 2]`.
    fn box_limits(self, n_var: usize) -> (Vec<f64>, Vec<f64>) {
        let (n_unit, half_width) = match self {
            UfId::Uf3 => (n_var, 0.0),
            UfId::Uf4 => (1, 2.0),
            UfId::Uf8 | UfId::Uf9 | UfId::Uf10 => (2, 2.0),
            _ => (1, 1.0),
        };
        let lower = (0..n_var)
            .map(|d| if d < n_unit { 0.0 } else { -half_width })
            .collect();
        let upper = (0..n_var)
            .map(|d| if d < n_unit { 1.0 } else { half_width })
            .collect();
        (lower, upper)
    }
}

/// One CEC 2009 UF problem with a fixed number of variables.
///
/// ```
/// use benchmarks::{Uf, UfId};
/// use moo::{Evaluation, Problem};
/// let uf1 = Uf::new(UfId::Uf1, 30).unwrap();
/// // x1 = 0 with every xj on the Pareto set (sin(jπ/n)) lies at (0, 1).
/// let x: Vec<f64> = (1..=30)
///     .map(|j| if j == 1 { 0.0 } else { (j as f64 * std::f64::consts::PI / 30.0).sin() })
///     .collect();
/// let mut e = Evaluation::for_problem(&uf1);
/// uf1.evaluate(&x, &mut e);
/// assert!((e.objectives[0] - 0.0).abs() < 1e-15 && (e.objectives[1] - 1.0).abs() < 1e-15);
/// assert!(Uf::new(UfId::Uf8, 4).is_err());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Uf {
    id: UfId,
    bounds: Bounds,
}

impl Uf {
    /// UF`id` with `n_var` variables; errors when `n_var` is below
    /// [`UfId::min_n_var`].
    pub fn new(id: UfId, n_var: usize) -> Result<Self, BenchmarkError> {
        if n_var < id.min_n_var() {
            return Err(BenchmarkError::TooFewVariables {
                problem: id.name().to_string(),
                n_var,
                min: id.min_n_var(),
            });
        }
        let (lower, upper) = id.box_limits(n_var);
        let bounds = Bounds::new(lower, upper).expect("UF boxes are finite and ordered");
        Ok(Self { id, bounds })
    }

    /// UF`id` at the competition dimension n = 30.
    pub fn standard(id: UfId) -> Self {
        Self::new(id, UfId::DEFAULT_N_VAR).expect("30 variables suit every UF problem")
    }

    /// Which UF problem this is.
    pub fn id(&self) -> UfId {
        self.id
    }
}

impl Problem for Uf {
    fn name(&self) -> &str {
        self.id.name()
    }

    fn n_obj(&self) -> usize {
        self.id.n_obj()
    }

    fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    fn evaluate(&self, x: &[f64], out: &mut Evaluation) {
        let f = &mut out.objectives;
        match self.id {
            UfId::Uf1 => uf1::evaluate(x, f),
            UfId::Uf2 => uf2::evaluate(x, f),
            UfId::Uf3 => uf3::evaluate(x, f),
            UfId::Uf4 => uf4::evaluate(x, f),
            UfId::Uf5 => uf5::evaluate(x, f),
            UfId::Uf6 => uf6::evaluate(x, f),
            UfId::Uf7 => uf7::evaluate(x, f),
            UfId::Uf8 => uf8::evaluate(x, f),
            UfId::Uf9 => uf9::evaluate(x, f),
            UfId::Uf10 => uf10::evaluate(x, f),
        }
    }

    fn reference_front(&self, n: usize) -> Option<Vec<Vec<f64>>> {
        if n == 0 {
            return Some(Vec::new());
        }
        Some(match self.id {
            UfId::Uf1 | UfId::Uf2 | UfId::Uf3 => uf1::front(n),
            UfId::Uf4 => uf4::front(n),
            UfId::Uf5 => uf5::front(),
            UfId::Uf6 => uf6::front(n),
            UfId::Uf7 => uf7::front(n),
            UfId::Uf8 | UfId::Uf10 => uf8::front(n),
            UfId::Uf9 => uf9::front(n),
        })
    }
}

/// `n` points `(t, shape(t))` with `t = i/(n − 1)`, the sampling of the
/// continuous two-objective fronts.
fn curve_front(n: usize, shape: impl Fn(f64) -> f64) -> Vec<Vec<f64>> {
    let last = (n.max(2) - 1) as f64;
    (0..n)
        .map(|i| {
            let f1 = i as f64 / last;
            vec![f1, shape(f1)]
        })
        .collect()
}

/// `cos(πt/2)` and `sin(πt/2)` with the quarter turn exact: `t = 1` gives
/// `(0, 1)`, as the shipped front files write it.
fn quarter_cos_sin(t: f64) -> (f64, f64) {
    if t == 1.0 {
        (0.0, 1.0)
    } else {
        let a = 0.5 * std::f64::consts::PI * t;
        (a.cos(), a.sin())
    }
}
