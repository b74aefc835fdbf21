//! Hypervolume of problems without an analytic front, the jMetal way (issue #13 item 6;
//! `algorithms.md` §6; [`pareto::indicators::normalized_hv`], the workspace's one
//! normalisation rule).
//!
//! For one problem, the **feasible** points of every run's final front — every algorithm of the
//! campaign and every external front ingested with it — form one union. Its component-wise
//! minimum and maximum (ideal and nadir) normalise each run's feasible front
//! ([`Normalization`]: a zero range is taken as 1), whose hypervolume is then taken with the
//! reference point 1.1 in every objective; a run with no feasible point has HV 0. The
//! reference is stored next to the campaign as `reference/<problem>.json` (ideal, nadir, how
//! many points and runs made it) and `reference/<problem>.csv` (the union's non-dominated
//! points), rebuilt whenever the report is, since every new run can move it.

use std::path::Path;

use pareto::indicators::{Normalization, REFERENCE_POINT};
use serde::Serialize;

use crate::error::LabError;

/// The HV reference of one problem.
#[derive(Debug, Clone, PartialEq)]
pub struct Reference {
    /// Problem name.
    pub problem: String,
    /// Ideal and nadir of the union of feasible points (`None`: no run found a feasible point).
    pub normalization: Option<Normalization>,
    /// Feasible points in the union.
    pub union_points: usize,
    /// Runs that contributed fronts.
    pub runs: usize,
    /// The union's non-dominated points.
    pub front: Vec<Vec<f64>>,
}

impl Reference {
    /// The reference of `problem` built from every run's feasible points.
    ///
    /// ```
    /// let fronts = vec![vec![vec![0.0, 2.0]], vec![vec![2.0, 0.0], vec![3.0, 3.0]]];
    /// let r = lab::reference::Reference::of("p", &fronts);
    /// let n = r.normalization.as_ref().unwrap();
    /// assert_eq!((n.ideal.clone(), n.nadir.clone()), (vec![0.0, 0.0], vec![3.0, 3.0]));
    /// assert_eq!(r.front.len(), 2);
    /// assert_eq!(r.hv(&[]), 0.0);
    /// ```
    pub fn of(problem: &str, fronts: &[Vec<Vec<f64>>]) -> Self {
        let union: Vec<&Vec<f64>> = fronts.iter().flatten().collect();
        let normalization = Normalization::of(&union);
        let front = if union.is_empty() {
            Vec::new()
        } else {
            moo::sorting::nondominated(&union, None)
                .into_iter()
                .map(|i| union[i].clone())
                .collect()
        };
        Self {
            problem: problem.to_string(),
            normalization,
            union_points: union.len(),
            runs: fronts.len(),
            front,
        }
    }

    /// Normalised hypervolume of one run's feasible points (0 for none).
    pub fn hv(&self, feasible: &[Vec<f64>]) -> f64 {
        self.normalization
            .as_ref()
            .map_or(0.0, |n| n.hypervolume(feasible))
    }

    /// Schott's spacing of one run's normalised feasible points (`None` below two points).
    pub fn spacing(&self, feasible: &[Vec<f64>]) -> Option<f64> {
        let n = self.normalization.as_ref()?;
        pareto::indicators::spacing(&n.apply_all(feasible)).filter(|v| v.is_finite())
    }

    /// Writes `DIR/<stem>.json` and `DIR/<stem>.csv` atomically (module docs).
    pub fn write(&self, dir: &Path, stem: &str) -> Result<(), LabError> {
        #[derive(Serialize)]
        struct Manifest<'a> {
            problem: &'a str,
            rule: &'static str,
            reference_point: f64,
            ideal: Option<&'a [f64]>,
            nadir: Option<&'a [f64]>,
            union_points: usize,
            runs: usize,
            front_points: usize,
        }
        std::fs::create_dir_all(dir).map_err(|e| LabError::io(dir, e))?;
        let manifest = Manifest {
            problem: &self.problem,
            rule: "union of every run's feasible final points; ideal/nadir normalisation \
                   (zero range taken as 1); HV with reference point 1.1 per objective",
            reference_point: REFERENCE_POINT,
            ideal: self.normalization.as_ref().map(|n| n.ideal.as_slice()),
            nadir: self.normalization.as_ref().map(|n| n.nadir.as_slice()),
            union_points: self.union_points,
            runs: self.runs,
            front_points: self.front.len(),
        };
        let json = dir.join(format!("{stem}.json"));
        let text = serde_json::to_string_pretty(&manifest).expect("manifest serializes");
        outfile::write_atomic(&json, text + "\n").map_err(|e| LabError::io(&json, e))?;
        crate::campaign::write_matrix(
            &dir.join(format!("{stem}.csv")),
            self.front.iter().map(Vec::as_slice),
        )
    }
}

/// The feasible rows of a front: those whose violation (`CV` file) is 0; all rows when there
/// is no violation column.
pub fn feasible_rows(objectives: Vec<Vec<f64>>, violations: Option<&[f64]>) -> Vec<Vec<f64>> {
    match violations {
        None => objectives,
        Some(v) => objectives
            .into_iter()
            .zip(v)
            .filter(|(_, &cv)| cv <= 0.0)
            .map(|(o, _)| o)
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hv_of_a_run_uses_the_union_normalisation() {
        let a = vec![vec![0.0, 1.0]];
        let b = vec![vec![1.0, 0.0]];
        let r = Reference::of("p", &[a.clone(), b.clone()]);
        // (0,1) normalised stays (0,1): box 1.1 × 0.1.
        assert!((r.hv(&a) - 0.11).abs() < 1e-12);
        assert!((r.hv(&[a[0].clone(), b[0].clone()]) - 0.21).abs() < 1e-12);
        let none = Reference::of("p", &[vec![], vec![]]);
        assert_eq!(none.hv(&a), 0.0);
        assert_eq!(none.union_points, 0);
    }

    #[test]
    fn infeasible_rows_are_dropped() {
        let rows = vec![vec![1.0], vec![2.0], vec![3.0]];
        assert_eq!(
            feasible_rows(rows.clone(), Some(&[0.0, 0.5, 0.0])),
            vec![vec![1.0], vec![3.0]]
        );
        assert_eq!(feasible_rows(rows.clone(), None), rows);
    }
}
