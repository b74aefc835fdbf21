//! The scalable DTLZ1–DTLZ4 problems (K. Deb, L. Thiele, M. Laumanns,
//! E. Zitzler, "Scalable test problems for evolutionary multiobjective
//! optimization", in *Evolutionary Multiobjective Optimization*, Springer
//! 2005, pp. 105–145).
//!
//! `M ≥ 2` objectives, `n = M + k − 1` variables in `[0, 1]`: the first
//! `M − 1` position variables place the point on the front, the last `k`
//! distance variables enter `g`, which is 0 on the Pareto set
//! (`x_i = 1/2` for every distance variable). The usual `k` is 5 for DTLZ1
//! and 10 for DTLZ2–DTLZ4. One file per problem holds its `g` and shape.
//!
//! # Reference fronts (count rule)
//!
//! `reference_front(n)` uses the Das–Dennis simplex lattice with `H`
//! divisions, `H` the largest value ≥ 1 whose lattice has at most `n`
//! points (`C(H + M − 1, M − 1)`; see
//! [`crate::sampling::simplex_lattice_divisions`]); when even `H = 1` (the
//! `M` corners) exceeds `n`, the `M` corners are returned. `n = 0` gives
//! none. DTLZ1 scales the lattice onto the plane `Σ f = 1/2`; DTLZ2–DTLZ4
//! project it radially onto the unit sphere `Σ f² = 1`. For `M = 2` this is
//! exactly `n` points; for `M = 3` and `n = 10000` it is `H = 139`,
//! 9870 points. [`Dtlz::natural_front_size`] is 10000 (M = 2: 1000).

mod dtlz1;
mod dtlz2;
mod dtlz3;
mod dtlz4;

use moo::{Bounds, Evaluation, Problem};

use crate::sampling::{simplex_lattice, simplex_lattice_divisions};
use crate::BenchmarkError;

/// Which DTLZ problem.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum DtlzId {
    /// Linear front `Σ f = 1/2`, multimodal `g` (11^k − 1 local fronts).
    Dtlz1,
    /// Spherical front `Σ f² = 1`, unimodal `g`.
    Dtlz2,
    /// DTLZ2's front with DTLZ1's multimodal `g`.
    Dtlz3,
    /// DTLZ2 with position variables raised to α = 100 (biased density).
    Dtlz4,
}

impl DtlzId {
    /// The four problems in order.
    pub const ALL: [DtlzId; 4] = [DtlzId::Dtlz1, DtlzId::Dtlz2, DtlzId::Dtlz3, DtlzId::Dtlz4];

    /// The objective count used when none is given.
    pub const DEFAULT_N_OBJ: usize = 3;

    /// `"DTLZ1"` … `"DTLZ4"`.
    pub fn name(self) -> &'static str {
        match self {
            DtlzId::Dtlz1 => "DTLZ1",
            DtlzId::Dtlz2 => "DTLZ2",
            DtlzId::Dtlz3 => "DTLZ3",
            DtlzId::Dtlz4 => "DTLZ4",
        }
    }

    /// The problem with this name (case-insensitive), if any.
    pub fn from_name(name: &str) -> Option<DtlzId> {
        DtlzId::ALL
            .into_iter()
            .find(|id| id.name().eq_ignore_ascii_case(name))
    }

    /// The usual number of distance variables: 5 (DTLZ1) or 10.
    pub fn default_k(self) -> usize {
        if self == DtlzId::Dtlz1 {
            5
        } else {
            10
        }
    }

    /// `M + k − 1` with the usual `k`.
    pub fn default_n_var(self, n_obj: usize) -> usize {
        n_obj + self.default_k() - 1
    }
}

/// One DTLZ problem with `M` objectives and `n ≥ M` variables in `[0, 1]`.
///
/// ```
/// use benchmarks::{Dtlz, DtlzId};
/// use moo::{Evaluation, Problem};
/// let p = Dtlz::with_default_n_var(DtlzId::Dtlz2, 3).unwrap();
/// assert_eq!(p.n_var(), 12);
/// let mut x = vec![0.5; 12];
/// x[0] = 0.0; // position variables (0, 0.5): the point lies on the sphere
/// let mut e = Evaluation::for_problem(&p);
/// p.evaluate(&x, &mut e);
/// let r2: f64 = e.objectives.iter().map(|f| f * f).sum();
/// assert!((r2 - 1.0).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Dtlz {
    id: DtlzId,
    n_obj: usize,
    bounds: Bounds,
}

impl Dtlz {
    /// DTLZ`id` with `n_obj ≥ 2` objectives and `n_var ≥ n_obj` variables
    /// (at least one distance variable).
    pub fn new(id: DtlzId, n_obj: usize, n_var: usize) -> Result<Self, BenchmarkError> {
        if n_obj < 2 {
            return Err(BenchmarkError::TooFewObjectives {
                problem: id.name().to_string(),
                n_obj,
                min: 2,
            });
        }
        if n_var < n_obj {
            return Err(BenchmarkError::TooFewVariables {
                problem: format!("{} with {n_obj} objectives", id.name()),
                n_var,
                min: n_obj,
            });
        }
        let bounds = Bounds::uniform(n_var, 0.0, 1.0).expect("[0, 1] is a valid box");
        Ok(Self { id, n_obj, bounds })
    }

    /// DTLZ`id` with `n_obj` objectives and the usual `k`
    /// ([`DtlzId::default_n_var`]).
    pub fn with_default_n_var(id: DtlzId, n_obj: usize) -> Result<Self, BenchmarkError> {
        Self::new(id, n_obj, id.default_n_var(n_obj.max(2)))
    }

    /// Which DTLZ problem this is.
    pub fn id(&self) -> DtlzId {
        self.id
    }

    /// The `n` used for the standard front sample: 1000 for `M = 2`,
    /// 10000 otherwise (see the module's count rule).
    pub fn natural_front_size(&self) -> usize {
        if self.n_obj == 2 {
            1000
        } else {
            10_000
        }
    }
}

impl Problem for Dtlz {
    fn name(&self) -> &str {
        self.id.name()
    }

    fn n_obj(&self) -> usize {
        self.n_obj
    }

    fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    fn evaluate(&self, x: &[f64], out: &mut Evaluation) {
        let f = &mut out.objectives;
        match self.id {
            DtlzId::Dtlz1 => dtlz1::evaluate(x, f),
            DtlzId::Dtlz2 => dtlz2::evaluate(x, f),
            DtlzId::Dtlz3 => dtlz3::evaluate(x, f),
            DtlzId::Dtlz4 => dtlz4::evaluate(x, f),
        }
    }

    fn reference_front(&self, n: usize) -> Option<Vec<Vec<f64>>> {
        if n == 0 {
            return Some(Vec::new());
        }
        let lattice = simplex_lattice(self.n_obj, simplex_lattice_divisions(self.n_obj, n));
        Some(match self.id {
            DtlzId::Dtlz1 => dtlz1::front(lattice),
            _ => dtlz2::front(lattice),
        })
    }
}

/// `(1 + g)` times the spherical shape of DTLZ2–DTLZ4 at the position
/// angles `θ_i = (π/2)·p_i`: `f_m = (1 + g) Π_{i < M−1−m} cos θ_i ·
/// sin θ_{M−1−m}` (no sine for m = 0).
/// `bias` maps each position variable first (identity except DTLZ4).
fn spherical(position: &[f64], bias: impl Fn(f64) -> f64, g: f64, f: &mut [f64]) {
    let n_obj = f.len();
    for (m, fm) in f.iter_mut().enumerate() {
        let mut value = 1.0 + g;
        let n_cos = n_obj - 1 - m;
        for &p in &position[..n_cos] {
            value *= (0.5 * std::f64::consts::PI * bias(p)).cos();
        }
        if m > 0 {
            value *= (0.5 * std::f64::consts::PI * bias(position[n_cos])).sin();
        }
        *fm = value;
    }
}

/// `100 (k + Σ ((x_i − 1/2)² − cos(20π(x_i − 1/2))))`, the multimodal
/// distance function of DTLZ1 and DTLZ3.
fn rastrigin_g(distance: &[f64]) -> f64 {
    let sum: f64 = distance
        .iter()
        .map(|&v| (v - 0.5) * (v - 0.5) - (20.0 * std::f64::consts::PI * (v - 0.5)).cos())
        .sum();
    100.0 * (distance.len() as f64 + sum)
}

/// `Σ (x_i − 1/2)²`, the distance function of DTLZ2 and DTLZ4.
fn sphere_g(distance: &[f64]) -> f64 {
    distance.iter().map(|&v| (v - 0.5) * (v - 0.5)).sum()
}
