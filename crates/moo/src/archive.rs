//! Bounded external archive of non-dominated solutions (`algorithms.md`
//! §3.4.5; jMetal's `Archive` as a first-class type).
//!
//! After every insertion the archive holds `ND_c(A ∪ Y)`: the members of the
//! old archive and the candidates that no other one constrained-dominates
//! (`crate::dominance`, Deb 2000), without exact duplicate objective vectors
//! (with equal violation; the earlier copy stays). If that is more than the
//! capacity, it is truncated by crowding (`crate::crowding`): iteratively by
//! default (Kukkonen & Deb 2006), or one-shot as in NSGA-II/MOJS.
//!
//! Nothing here is random: members keep their insertion order (survivors of
//! the old archive first, then accepted candidates in the order given), and
//! truncation ties go against the highest index, i.e. the newest member.

pub use crate::crowding::Truncation;

use crate::crowding::truncate_by_crowding;
use crate::dominance::{compare, Dominance};
use crate::error::MooError;
use crate::solution::Solution;

/// A capacity-bounded archive of mutually non-dominated solutions.
///
/// ```
/// use moo::archive::{Archive, Truncation};
/// use moo::{Evaluation, Solution};
/// let sol = |f: [f64; 2]| Solution::new(vec![], Evaluation { objectives: f.to_vec(), constraints: vec![] });
/// let mut a = Archive::new(3, Truncation::Iterative).unwrap();
/// a.insert_all([[0.0, 4.0], [1.0, 3.0], [2.0, 2.0], [1.0, 3.0], [3.0, 3.0], [4.0, 0.0]].map(sol));
/// // (3,3) is dominated, the second (1,3) is a duplicate, and of the four
/// // left the most crowded interior point goes.
/// let kept: Vec<&[f64]> = a.objectives().collect();
/// assert_eq!(kept, vec![&[0.0, 4.0][..], &[2.0, 2.0], &[4.0, 0.0]]);
/// assert_eq!(a.ideal_point(), Some(vec![0.0, 0.0]));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Archive {
    capacity: usize,
    truncation: Truncation,
    members: Vec<Solution>,
}

impl Archive {
    /// An empty archive holding at most `capacity` solutions.
    ///
    /// ```
    /// use moo::archive::{Archive, Truncation};
    /// assert!(Archive::new(0, Truncation::Iterative).is_err());
    /// assert_eq!(Archive::new(100, Truncation::default()).unwrap().capacity(), 100);
    /// ```
    pub fn new(capacity: usize, truncation: Truncation) -> Result<Self, MooError> {
        if capacity == 0 {
            return Err(MooError::InvalidParameter {
                algorithm: "archive".to_string(),
                name: "capacity".to_string(),
                value: "0".to_string(),
                expected: "at least 1".to_string(),
            });
        }
        Ok(Self {
            capacity,
            truncation,
            members: Vec::new(),
        })
    }

    /// Maximum number of members.
    pub fn capacity(&self) -> usize {
        self.capacity
    }

    /// How the archive is cut back to its capacity.
    pub fn truncation(&self) -> Truncation {
        self.truncation
    }

    /// Number of members.
    pub fn len(&self) -> usize {
        self.members.len()
    }

    /// True when the archive has no member.
    pub fn is_empty(&self) -> bool {
        self.members.is_empty()
    }

    /// The members, in their deterministic (insertion) order.
    pub fn members(&self) -> &[Solution] {
        &self.members
    }

    /// The members, consuming the archive.
    pub fn into_members(self) -> Vec<Solution> {
        self.members
    }

    /// The members' objective vectors, in member order.
    pub fn objectives(&self) -> impl ExactSizeIterator<Item = &[f64]> + '_ {
        self.members.iter().map(|s| s.objectives.as_slice())
    }

    /// Component-wise minimum of the members' objectives (`None` when
    /// empty).
    pub fn ideal_point(&self) -> Option<Vec<f64>> {
        let mut objectives = self.objectives();
        let mut ideal = objectives.next()?.to_vec();
        for f in objectives {
            for (z, &v) in ideal.iter_mut().zip(f) {
                *z = z.min(v);
            }
        }
        Some(ideal)
    }

    /// `A ← ND_c(A ∪ candidates)` without duplicates, then truncation to the
    /// capacity (see the module docs).
    ///
    /// # Panics
    /// When a candidate breaks the solution contract (see
    /// [`Archive::try_insert_all`]); the message names the candidate and the
    /// value. Solutions built through `evaluate_checked` always satisfy it.
    pub fn insert_all(&mut self, candidates: impl IntoIterator<Item = Solution>) {
        if let Err(e) = self.try_insert_all(candidates) {
            panic!("{e}");
        }
    }

    /// As [`Archive::insert_all`], but a candidate with a non-finite
    /// objective, a negative or non-finite violation, or an objective count
    /// different from the archive's is an error, and the archive is then
    /// left unchanged.
    pub fn try_insert_all(
        &mut self,
        candidates: impl IntoIterator<Item = Solution>,
    ) -> Result<(), MooError> {
        let candidates: Vec<Solution> = candidates.into_iter().collect();
        self.validate(&candidates)?;
        for candidate in candidates {
            self.insert_one(candidate);
        }
        if self.members.len() > self.capacity {
            let kept = truncate_by_crowding(&self.members, self.capacity, self.truncation);
            let mut keep = vec![false; self.members.len()];
            for i in kept {
                keep[i] = true;
            }
            let mut flags = keep.into_iter();
            self.members.retain(|_| flags.next().unwrap_or(false));
        }
        Ok(())
    }

    /// Adds one candidate to the (mutually non-dominated) member list.
    fn insert_one(&mut self, candidate: Solution) {
        // If a member dominates the candidate, the candidate dominates no
        // member (that member would dominate it too), so the scan can stop
        // at the first rejection without having marked anything.
        let mut dominated: Vec<usize> = Vec::new();
        for (i, member) in self.members.iter().enumerate() {
            match compare(member, &candidate) {
                Dominance::Dominates | Dominance::Equal => return,
                Dominance::Dominated => dominated.push(i),
                Dominance::NonDominated => {}
            }
        }
        if !dominated.is_empty() {
            let mut next = dominated.into_iter().peekable();
            let mut index = 0;
            self.members.retain(|_| {
                let drop = next.peek() == Some(&index);
                if drop {
                    next.next();
                }
                index += 1;
                !drop
            });
        }
        self.members.push(candidate);
    }

    fn validate(&self, candidates: &[Solution]) -> Result<(), MooError> {
        let invalid = |name: String, value: String, expected: String| MooError::InvalidParameter {
            algorithm: "archive".to_string(),
            name,
            value,
            expected,
        };
        let n_obj = self
            .members
            .first()
            .or(candidates.first())
            .map_or(0, |s| s.objectives.len());
        for (c, s) in candidates.iter().enumerate() {
            if s.objectives.len() != n_obj {
                return Err(invalid(
                    format!("candidate[{c}].objectives"),
                    format!("{} values", s.objectives.len()),
                    format!("{n_obj} objectives like the archive"),
                ));
            }
            if let Some((k, v)) = s
                .objectives
                .iter()
                .enumerate()
                .find(|(_, v)| !v.is_finite())
            {
                return Err(invalid(
                    format!("candidate[{c}].objectives[{k}]"),
                    v.to_string(),
                    "a finite objective value".to_string(),
                ));
            }
            if !(s.violation.is_finite() && s.violation >= 0.0) {
                return Err(invalid(
                    format!("candidate[{c}].violation"),
                    s.violation.to_string(),
                    "a finite violation >= 0".to_string(),
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::problem::Evaluation;

    fn sol(f: &[f64], violation: f64) -> Solution {
        let constraints = if violation > 0.0 {
            vec![violation]
        } else {
            vec![0.0]
        };
        Solution::new(
            vec![],
            Evaluation {
                objectives: f.to_vec(),
                constraints,
            },
        )
    }

    #[test]
    fn bad_candidates_are_rejected_and_leave_the_archive_unchanged() {
        let mut a = Archive::new(5, Truncation::OneShot).unwrap();
        a.insert_all([sol(&[1.0, 1.0], 0.0)]);
        let before = a.clone();
        let e = a
            .try_insert_all([sol(&[0.0, 0.0], 0.0), sol(&[0.0, f64::NAN], 0.0)])
            .unwrap_err();
        assert!(e.to_string().contains("candidate[1].objectives[1]"), "{e}");
        let e = a.try_insert_all([sol(&[0.0], 0.0)]).unwrap_err();
        assert!(e.to_string().contains("2 objectives"), "{e}");
        let mut s = sol(&[0.0, 0.0], 0.0);
        s.violation = -1.0;
        assert!(a.try_insert_all([s]).is_err());
        assert_eq!(a, before);
    }

    #[test]
    fn dominated_member_is_replaced_in_place_of_order() {
        let mut a = Archive::new(10, Truncation::Iterative).unwrap();
        a.insert_all([
            sol(&[0.0, 3.0], 0.0),
            sol(&[2.0, 2.0], 0.0),
            sol(&[3.0, 0.0], 0.0),
        ]);
        a.insert_all([sol(&[1.0, 1.0], 0.0)]);
        let kept: Vec<&[f64]> = a.objectives().collect();
        assert_eq!(kept, vec![&[0.0, 3.0][..], &[3.0, 0.0], &[1.0, 1.0]]);
    }
}
