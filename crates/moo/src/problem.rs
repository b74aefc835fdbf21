//! The problem concept: what the engine optimizes.
//!
//! Shaped after pagmo's "anything with `fitness` + `bounds` is a problem" and
//! pymoo's `Problem(n_var, n_obj, n_constr, xl, xu)`. Objectives are minimized
//! and always finite; infeasibility is reported separately as one non-negative
//! amount per named constraint group, whose sum is the violation used by
//! constrained domination (Deb 2000; `algorithms.md` §0).

use crate::error::MooError;

/// Per-variable box `[lower_d, upper_d]`, validated on construction.
///
/// ```
/// use moo::Bounds;
/// let b = Bounds::new(vec![0.0, -1.0], vec![1.0, 1.0]).unwrap();
/// assert_eq!(b.len(), 2);
/// assert_eq!(b.width(1), 2.0);
/// assert!(Bounds::new(vec![1.0], vec![0.0]).is_err());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Bounds {
    lower: Vec<f64>,
    upper: Vec<f64>,
}

impl Bounds {
    /// Bounds from lower and upper vectors; rejects empty, mismatched,
    /// non-finite or inverted bounds.
    pub fn new(lower: Vec<f64>, upper: Vec<f64>) -> Result<Self, MooError> {
        if lower.len() != upper.len() {
            return Err(MooError::BoundsLengthMismatch {
                lower: lower.len(),
                upper: upper.len(),
            });
        }
        for (index, (&lo, &hi)) in lower.iter().zip(&upper).enumerate() {
            if !lo.is_finite() || !hi.is_finite() {
                return Err(MooError::NonFiniteBound {
                    index,
                    lower: lo,
                    upper: hi,
                });
            }
            if lo > hi {
                return Err(MooError::InvertedBound {
                    index,
                    lower: lo,
                    upper: hi,
                });
            }
        }
        Ok(Self { lower, upper })
    }

    /// `n` variables, all in `[lower, upper]`.
    pub fn uniform(n: usize, lower: f64, upper: f64) -> Result<Self, MooError> {
        Self::new(vec![lower; n], vec![upper; n])
    }

    /// Number of variables.
    pub fn len(&self) -> usize {
        self.lower.len()
    }

    /// True when there are no variables.
    pub fn is_empty(&self) -> bool {
        self.lower.is_empty()
    }

    /// Lower bounds.
    pub fn lower(&self) -> &[f64] {
        &self.lower
    }

    /// Upper bounds.
    pub fn upper(&self) -> &[f64] {
        &self.upper
    }

    /// `upper_d − lower_d`.
    pub fn width(&self, d: usize) -> f64 {
        self.upper[d] - self.lower[d]
    }

    /// True when every coordinate of `x` lies inside the box.
    pub fn contains(&self, x: &[f64]) -> bool {
        x.len() == self.len()
            && x.iter()
                .zip(self.lower.iter().zip(&self.upper))
                .all(|(&v, (&lo, &hi))| v >= lo && v <= hi)
    }
}

/// The output buffer a problem writes into: objectives and one constraint
/// amount per group. Allocated once per individual and reused.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// Objective values (minimized), length `n_obj`.
    pub objectives: Vec<f64>,
    /// One non-negative amount per constraint group, length `n_constraints`.
    pub constraints: Vec<f64>,
}

impl Evaluation {
    /// A zeroed buffer for `n_obj` objectives and `n_constraints` groups.
    pub fn new(n_obj: usize, n_constraints: usize) -> Self {
        Self {
            objectives: vec![0.0; n_obj],
            constraints: vec![0.0; n_constraints],
        }
    }

    /// A zeroed buffer shaped for `problem`.
    pub fn for_problem<P: Problem + ?Sized>(problem: &P) -> Self {
        Self::new(problem.n_obj(), problem.n_constraints())
    }

    /// Total violation: the sum of the group amounts (0 means feasible).
    pub fn violation(&self) -> f64 {
        self.constraints.iter().sum()
    }

    /// Number of groups with a positive amount.
    pub fn violated_groups(&self) -> usize {
        self.constraints.iter().filter(|&&c| c > 0.0).count()
    }
}

/// A (possibly constrained) multi-objective minimization problem.
///
/// Implementors must be `Sync`: the executor evaluates batches in parallel.
/// `evaluate` must be a pure function of `x` (no interior randomness), which
/// is what makes runs reproducible whatever the thread count.
///
/// ```
/// use moo::{Bounds, Evaluation, Problem};
/// struct Sphere2 { bounds: Bounds }
/// impl Problem for Sphere2 {
///     fn name(&self) -> &str { "sphere2" }
///     fn n_obj(&self) -> usize { 2 }
///     fn bounds(&self) -> &Bounds { &self.bounds }
///     fn evaluate(&self, x: &[f64], out: &mut Evaluation) {
///         out.objectives[0] = x.iter().map(|v| v * v).sum();
///         out.objectives[1] = x.iter().map(|v| (v - 1.0).powi(2)).sum();
///     }
/// }
/// let p = Sphere2 { bounds: Bounds::uniform(3, -2.0, 2.0).unwrap() };
/// let mut e = Evaluation::for_problem(&p);
/// p.evaluate(&[0.0, 0.0, 0.0], &mut e);
/// assert_eq!(e.objectives, vec![0.0, 3.0]);
/// assert_eq!(p.n_var(), 3);
/// ```
pub trait Problem: Sync {
    /// Short identifier, e.g. `"UF1"`.
    fn name(&self) -> &str;
    /// Number of objectives M.
    fn n_obj(&self) -> usize;
    /// The decision box.
    fn bounds(&self) -> &Bounds;
    /// Writes the objectives and constraint amounts of `x` into `out`.
    fn evaluate(&self, x: &[f64], out: &mut Evaluation);

    /// Number of decision variables D (the length of the bounds).
    fn n_var(&self) -> usize {
        self.bounds().len()
    }
    /// Names of the constraint groups (empty for unconstrained problems).
    fn constraint_names(&self) -> &[String] {
        &[]
    }
    /// Number of constraint groups K.
    fn n_constraints(&self) -> usize {
        self.constraint_names().len()
    }
    /// Initial solutions the problem offers (e.g. a graph-search path over a map), best first;
    /// default none. The [`Executor`](crate::executor::Executor) places at most a fraction of
    /// them (default 10 % of N) in the first initial batch of every algorithm, clamped into
    /// [`Problem::bounds`]; they are evaluated and counted like any other point. Called once per
    /// run, on the calling thread; must be deterministic.
    fn seeds(&self) -> Vec<Vec<f64>> {
        Vec::new()
    }
    /// `n` points of the true Pareto front, when known analytically.
    fn reference_front(&self, _n: usize) -> Option<Vec<Vec<f64>>> {
        None
    }
}

/// Checks the problem's declared shape: at least one variable and objective.
pub fn validate_problem<P: Problem + ?Sized>(problem: &P) -> Result<(), MooError> {
    if problem.n_var() == 0 {
        return Err(MooError::ZeroVariables {
            problem: problem.name().to_string(),
        });
    }
    if problem.n_obj() == 0 {
        return Err(MooError::ZeroObjectives {
            problem: problem.name().to_string(),
        });
    }
    Ok(())
}

/// Evaluates `x` and checks the contract: finite objectives, finite
/// non-negative constraint amounts. A violation of the contract is an error
/// naming the problem and the offending value, never a silently sorted NaN.
pub fn evaluate_checked<P: Problem + ?Sized>(
    problem: &P,
    x: &[f64],
    out: &mut Evaluation,
) -> Result<(), MooError> {
    if x.len() != problem.n_var() {
        return Err(MooError::WrongVariableCount {
            problem: problem.name().to_string(),
            expected: problem.n_var(),
            got: x.len(),
        });
    }
    problem.evaluate(x, out);
    if let Some((index, &value)) = out
        .objectives
        .iter()
        .enumerate()
        .find(|(_, v)| !v.is_finite())
    {
        return Err(MooError::NonFiniteObjective {
            problem: problem.name().to_string(),
            index,
            value,
        });
    }
    if let Some((index, &value)) = out
        .constraints
        .iter()
        .enumerate()
        .find(|(_, v)| !(v.is_finite() && **v >= 0.0))
    {
        let group = problem
            .constraint_names()
            .get(index)
            .cloned()
            .unwrap_or_else(|| format!("#{index}"));
        return Err(MooError::InvalidConstraintAmount {
            problem: problem.name().to_string(),
            group,
            value,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Bad {
        bounds: Bounds,
    }
    impl Problem for Bad {
        fn name(&self) -> &str {
            "bad"
        }
        fn n_obj(&self) -> usize {
            1
        }
        fn bounds(&self) -> &Bounds {
            &self.bounds
        }
        fn evaluate(&self, x: &[f64], out: &mut Evaluation) {
            out.objectives[0] = if x[0] > 0.5 { f64::NAN } else { x[0] };
        }
    }

    #[test]
    fn bounds_reject_bad_input() {
        assert!(matches!(
            Bounds::new(vec![0.0], vec![f64::NAN]),
            Err(MooError::NonFiniteBound { index: 0, .. })
        ));
        assert!(matches!(
            Bounds::new(vec![0.0, 2.0], vec![1.0, 1.0]),
            Err(MooError::InvertedBound { index: 1, .. })
        ));
        assert!(matches!(
            Bounds::new(vec![0.0], vec![1.0, 2.0]),
            Err(MooError::BoundsLengthMismatch { .. })
        ));
        assert!(Bounds::new(vec![1.0], vec![1.0]).is_ok());
    }

    #[test]
    fn non_finite_objective_is_an_error() {
        let p = Bad {
            bounds: Bounds::uniform(1, 0.0, 1.0).unwrap(),
        };
        let mut e = Evaluation::for_problem(&p);
        assert!(evaluate_checked(&p, &[0.2], &mut e).is_ok());
        let err = evaluate_checked(&p, &[0.9], &mut e).unwrap_err();
        assert!(err.to_string().contains("non-finite objective"));
        assert!(evaluate_checked(&p, &[0.2, 0.1], &mut e).is_err());
    }

    #[test]
    fn zero_shape_is_rejected() {
        let p = Bad {
            bounds: Bounds::new(vec![], vec![]).unwrap(),
        };
        assert!(matches!(
            validate_problem(&p),
            Err(MooError::ZeroVariables { .. })
        ));
    }
}
