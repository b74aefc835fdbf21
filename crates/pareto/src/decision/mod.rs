//! Choosing one solution from a Pareto set (`algorithms.md` §6.7): weighted
//! sum, TOPSIS and knee point, each on the front normalised by its own ideal
//! and nadir ([`normalize_front`]).
//!
//! Every rule returns the chosen **index** into the given slice (`None` for an
//! empty set). Ties are broken the same way everywhere: the smaller raw first
//! objective, then the lower index, so a choice is deterministic. The
//! unchecked functions return `None` on input their `try_*` twin rejects.

mod knee;
mod normalize;
mod topsis;
mod weighted;

use std::fmt;
use std::str::FromStr;

pub use crate::error::{DecisionError, UnknownRule};
pub use knee::{knee_point, try_knee_point};
pub use normalize::{ideal_nadir, normalize_front, try_normalize_front};
pub use topsis::{topsis, topsis_closeness, try_topsis};
pub use weighted::{try_weighted_sum, weighted_sum};

/// Checks rows are non-empty, finite and of one length; returns that length,
/// or `None` for an empty set.
pub(crate) fn check_points<P: AsRef<[f64]>>(
    rule: &'static str,
    points: &[P],
) -> Result<Option<usize>, DecisionError> {
    let Some(first) = points.first() else {
        return Ok(None);
    };
    let m = first.as_ref().len();
    if m == 0 {
        return Err(DecisionError::NoObjectives { rule });
    }
    for (index, p) in points.iter().enumerate() {
        let p = p.as_ref();
        if p.len() != m {
            return Err(DecisionError::DimensionMismatch {
                rule,
                index,
                expected: m,
                found: p.len(),
            });
        }
        if let Some((objective, &value)) = p.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(DecisionError::NonFinite {
                rule,
                index,
                objective,
                value,
            });
        }
    }
    Ok(Some(m))
}

/// Checks there is one finite, non-negative weight per objective.
pub(crate) fn check_weights(
    rule: &'static str,
    weights: &[f64],
    m: usize,
) -> Result<(), DecisionError> {
    if weights.len() != m {
        return Err(DecisionError::WeightCount {
            rule,
            expected: m,
            found: weights.len(),
        });
    }
    if let Some((index, &value)) = weights
        .iter()
        .enumerate()
        .find(|(_, w)| !(w.is_finite() && **w >= 0.0))
    {
        return Err(DecisionError::BadWeight { rule, index, value });
    }
    Ok(())
}

/// Index of the best score under `better`; exact ties go to the smaller raw
/// first objective, then the lower index. `None` for no scores.
pub(crate) fn pick_best<P: AsRef<[f64]>>(
    scores: &[f64],
    points: &[P],
    better: impl Fn(f64, f64) -> bool,
) -> Option<usize> {
    let mut best: Option<usize> = None;
    for (i, &s) in scores.iter().enumerate() {
        best = match best {
            None => Some(i),
            Some(b) if better(s, scores[b]) => Some(i),
            Some(b) if s == scores[b] && points[i].as_ref()[0] < points[b].as_ref()[0] => Some(i),
            keep => keep,
        };
    }
    best
}

/// One of the three rules, chosen by name (`"weighted"`, `"topsis"`,
/// `"knee"`), e.g. from a command-line flag.
///
/// ```
/// use pareto::decision::DecisionRule;
/// let rule: DecisionRule = "knee".parse().unwrap();
/// let f = [[0.0, 10.0], [1.0, 1.0], [10.0, 0.0]];
/// assert_eq!(rule.choose(&f, &[]), Some(1));
/// assert_eq!(rule.to_string(), "knee");
/// assert!("pareto".parse::<DecisionRule>().is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum DecisionRule {
    /// [`weighted_sum`].
    Weighted,
    /// [`topsis`].
    Topsis,
    /// [`knee_point`] (ignores the weights).
    Knee,
}

impl DecisionRule {
    /// All rules, in report order.
    pub const ALL: [DecisionRule; 3] = [
        DecisionRule::Weighted,
        DecisionRule::Topsis,
        DecisionRule::Knee,
    ];

    /// The rule's name, as parsed by `FromStr`.
    pub fn name(&self) -> &'static str {
        match self {
            DecisionRule::Weighted => "weighted",
            DecisionRule::Topsis => "topsis",
            DecisionRule::Knee => "knee",
        }
    }

    /// The chosen index, or `None` for an empty set or invalid input (see
    /// [`DecisionRule::try_choose`]). `weights` is ignored by the knee rule.
    pub fn choose<P: AsRef<[f64]>>(&self, points: &[P], weights: &[f64]) -> Option<usize> {
        self.try_choose(points, weights).ok().flatten()
    }

    /// Checked choice: the errors of the underlying `try_*` function.
    pub fn try_choose<P: AsRef<[f64]>>(
        &self,
        points: &[P],
        weights: &[f64],
    ) -> Result<Option<usize>, DecisionError> {
        match self {
            DecisionRule::Weighted => try_weighted_sum(points, weights),
            DecisionRule::Topsis => try_topsis(points, weights),
            DecisionRule::Knee => try_knee_point(points),
        }
    }
}

impl fmt::Display for DecisionRule {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for DecisionRule {
    type Err = UnknownRule;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "weighted" => Ok(DecisionRule::Weighted),
            "topsis" => Ok(DecisionRule::Topsis),
            "knee" => Ok(DecisionRule::Knee),
            other => Err(UnknownRule(other.to_string())),
        }
    }
}
