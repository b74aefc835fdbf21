//! Looking benchmark problems up by name, for the CLI and experiment files.
//!
//! Names are case-insensitive: `UF1` … `UF10`, `ZDT1` … `ZDT4`, `ZDT6`,
//! `DTLZ1` … `DTLZ4`. A DTLZ name may carry its objective count after a
//! colon, `DTLZ2:5`; without it M = 3. The optional `n_var` overrides the
//! default dimension (UF 30; ZDT 30 or 10; DTLZ `M + k − 1`).

use moo::{Bounds, Evaluation, Problem};

use crate::{BenchmarkError, Dtlz, DtlzId, Uf, UfId, Zdt, ZdtId};

/// Any registered benchmark. It is itself a [`Problem`] (delegating to the
/// wrapped one) and knows the size of its standard front sample.
#[derive(Debug, Clone, PartialEq)]
pub enum Benchmark {
    /// A CEC 2009 UF problem.
    Uf(Uf),
    /// A ZDT problem.
    Zdt(Zdt),
    /// A DTLZ problem.
    Dtlz(Dtlz),
}

impl Benchmark {
    fn inner(&self) -> &(dyn Problem + Send + Sync) {
        match self {
            Benchmark::Uf(p) => p,
            Benchmark::Zdt(p) => p,
            Benchmark::Dtlz(p) => p,
        }
    }

    /// The `n` to pass to `reference_front` for the standard sample: the
    /// row count of `shared/data/pf/UF*.csv` for UF (1000, 21 or 10000),
    /// 1000 for ZDT, the DTLZ rule of [`Dtlz::natural_front_size`].
    pub fn natural_front_size(&self) -> usize {
        match self {
            Benchmark::Uf(p) => p.id().natural_front_size(),
            Benchmark::Zdt(p) => p.id().natural_front_size(),
            Benchmark::Dtlz(p) => p.natural_front_size(),
        }
    }

    /// The standard reference front: `reference_front(natural_front_size())`.
    pub fn natural_reference_front(&self) -> Vec<Vec<f64>> {
        self.inner()
            .reference_front(self.natural_front_size())
            .expect("every benchmark has an analytic front")
    }
}

impl Problem for Benchmark {
    fn name(&self) -> &str {
        self.inner().name()
    }
    fn n_obj(&self) -> usize {
        self.inner().n_obj()
    }
    fn bounds(&self) -> &Bounds {
        self.inner().bounds()
    }
    fn evaluate(&self, x: &[f64], out: &mut Evaluation) {
        self.inner().evaluate(x, out)
    }
    fn reference_front(&self, n: usize) -> Option<Vec<Vec<f64>>> {
        self.inner().reference_front(n)
    }
}

/// The registered names, in order: UF1–UF10, ZDT1–ZDT4, ZDT6, DTLZ1–DTLZ4.
///
/// ```
/// let names = benchmarks::names();
/// assert_eq!(names.len(), 19);
/// assert_eq!(names[0], "UF1");
/// assert!(names.contains(&"DTLZ4"));
/// ```
pub fn names() -> Vec<&'static str> {
    UfId::ALL
        .iter()
        .map(|id| id.name())
        .chain(ZdtId::ALL.iter().map(|id| id.name()))
        .chain(DtlzId::ALL.iter().map(|id| id.name()))
        .collect()
}

/// Size limits of problems built from user text (a name such as `DTLZ2:5`
/// and an optional `n_var`), checked before anything is allocated: without
/// them `DTLZ2:1000000000` would ask for a 10⁹-variable box.
///
/// ```
/// let tight = benchmarks::ProblemLimits { max_n_var: 10, ..Default::default() };
/// let e = benchmarks::lookup_with("UF1", None, &tight).unwrap_err().to_string();
/// assert!(e.contains("n_var = 30 exceeds the limit of 10"), "{e}");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ProblemLimits {
    /// Most decision variables (100 000); the CLI's limit `variables`.
    pub max_n_var: usize,
    /// Most objectives (100); the CLI's limit `objectives`.
    pub max_n_obj: usize,
}

impl Default for ProblemLimits {
    fn default() -> Self {
        Self {
            max_n_var: 100_000,
            max_n_obj: 100,
        }
    }
}

impl ProblemLimits {
    fn check(
        &self,
        name: &str,
        what: &'static str,
        value: usize,
        limit: usize,
        limit_name: &'static str,
    ) -> Result<(), BenchmarkError> {
        if value > limit {
            return Err(BenchmarkError::TooLarge {
                name: name.to_string(),
                what,
                value,
                limit,
                limit_name,
            });
        }
        Ok(())
    }
}

/// The benchmark called `name` with `n_var` variables (its default when
/// `None`), as the [`Benchmark`] enum, under the default [`ProblemLimits`].
///
/// ```
/// use moo::Problem;
/// let p = benchmarks::lookup("dtlz2:5", None).unwrap();
/// assert_eq!((p.n_obj(), p.n_var()), (5, 14));
/// assert_eq!(p.natural_front_size(), 10_000);
/// ```
pub fn lookup(name: &str, n_var: Option<usize>) -> Result<Benchmark, BenchmarkError> {
    lookup_with(name, n_var, &ProblemLimits::default())
}

/// [`lookup`] under explicit size limits.
pub fn lookup_with(
    name: &str,
    n_var: Option<usize>,
    limits: &ProblemLimits,
) -> Result<Benchmark, BenchmarkError> {
    let trimmed = name.trim();
    if let Some(n) = n_var {
        limits.check(trimmed, "n_var", n, limits.max_n_var, "variables")?;
    }
    let (base, suffix) = match trimmed.split_once(':') {
        Some((base, suffix)) => (base.trim(), Some(suffix.trim())),
        None => (trimmed, None),
    };
    if let Some(id) = DtlzId::from_name(base) {
        let n_obj = match suffix {
            None => DtlzId::DEFAULT_N_OBJ,
            Some(text) => text
                .parse::<usize>()
                .map_err(|_| BenchmarkError::BadObjectiveCount {
                    name: trimmed.to_string(),
                    value: text.to_string(),
                    expected: "an integer M >= 2, e.g. DTLZ2:5".to_string(),
                })?,
        };
        limits.check(trimmed, "n_obj", n_obj, limits.max_n_obj, "objectives")?;
        let n_var = n_var.unwrap_or_else(|| id.default_n_var(n_obj));
        limits.check(trimmed, "n_var", n_var, limits.max_n_var, "variables")?;
        return Dtlz::new(id, n_obj, n_var).map(Benchmark::Dtlz);
    }
    let fixed_objectives = |problem: &str| BenchmarkError::BadObjectiveCount {
        name: trimmed.to_string(),
        value: suffix.unwrap_or_default().to_string(),
        expected: format!("no `:M` suffix; {problem} has a fixed number of objectives"),
    };
    if let Some(id) = UfId::from_name(base) {
        if suffix.is_some() {
            return Err(fixed_objectives(id.name()));
        }
        let n_var = n_var.unwrap_or(UfId::DEFAULT_N_VAR);
        limits.check(trimmed, "n_var", n_var, limits.max_n_var, "variables")?;
        return Uf::new(id, n_var).map(Benchmark::Uf);
    }
    if let Some(id) = ZdtId::from_name(base) {
        if suffix.is_some() {
            return Err(fixed_objectives(id.name()));
        }
        let n_var = n_var.unwrap_or(id.default_n_var());
        limits.check(trimmed, "n_var", n_var, limits.max_n_var, "variables")?;
        return Zdt::new(id, n_var).map(Benchmark::Zdt);
    }
    Err(BenchmarkError::UnknownProblem {
        name: trimmed.to_string(),
        known: format!("{} (DTLZ names take an optional `:M`)", names().join(", ")),
    })
}

/// The benchmark called `name` (case-insensitive) with `n_var` variables
/// (its default when `None`), boxed.
///
/// ```
/// let p = benchmarks::by_name("ZDT4", None).unwrap();
/// assert_eq!(p.n_var(), 10);
/// let err = benchmarks::by_name("zdt5", None).err().unwrap().to_string();
/// assert!(err.contains("unknown benchmark problem `zdt5`") && err.contains("ZDT6"));
/// assert!(benchmarks::by_name("UF9", Some(4)).is_err());
/// ```
pub fn by_name(
    name: &str,
    n_var: Option<usize>,
) -> Result<Box<dyn Problem + Send + Sync>, BenchmarkError> {
    lookup(name, n_var).map(|b| Box::new(b) as Box<dyn Problem + Send + Sync>)
}

/// [`by_name`] under explicit size limits.
pub fn by_name_with(
    name: &str,
    n_var: Option<usize>,
    limits: &ProblemLimits,
) -> Result<Box<dyn Problem + Send + Sync>, BenchmarkError> {
    lookup_with(name, n_var, limits).map(|b| Box::new(b) as Box<dyn Problem + Send + Sync>)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_name_resolves_with_its_defaults() {
        for name in names() {
            let p = lookup(name, None).unwrap();
            assert_eq!(p.name(), name);
            let lower = lookup(&name.to_lowercase(), None).unwrap();
            assert_eq!(lower, p);
        }
        assert_eq!(lookup("UF8", None).unwrap().n_obj(), 3);
        assert_eq!(lookup("DTLZ1", None).unwrap().n_var(), 7);
        assert_eq!(lookup("DTLZ3", None).unwrap().n_var(), 12);
        assert_eq!(lookup("ZDT1", None).unwrap().n_var(), 30);
        assert_eq!(lookup("ZDT6", None).unwrap().n_var(), 10);
        assert_eq!(lookup("UF1", Some(10)).unwrap().n_var(), 10);
        assert_eq!(lookup("DTLZ1:2", None).unwrap().n_var(), 6);
    }

    #[test]
    fn bad_names_and_suffixes_are_errors() {
        assert!(matches!(
            lookup("UF0", None),
            Err(BenchmarkError::UnknownProblem { .. })
        ));
        assert!(matches!(
            lookup("DTLZ2:x", None),
            Err(BenchmarkError::BadObjectiveCount { .. })
        ));
        assert!(matches!(
            lookup("DTLZ2:1", None),
            Err(BenchmarkError::TooFewObjectives { n_obj: 1, .. })
        ));
        assert!(matches!(
            lookup("UF1:3", None),
            Err(BenchmarkError::BadObjectiveCount { .. })
        ));
        assert!(matches!(
            lookup("UF1", Some(2)),
            Err(BenchmarkError::TooFewVariables { min: 3, .. })
        ));
    }

    #[test]
    fn huge_sizes_are_refused_before_allocation() {
        let e = lookup("DTLZ2:1000000000", None).unwrap_err().to_string();
        assert_eq!(
            e,
            "benchmark problem `DTLZ2:1000000000`: n_obj = 1000000000 exceeds the limit of \
             100; raise the limit `objectives` to accept it (firepath: `--limit objectives=N`)"
        );
        let e = lookup("uf1", Some(1_000_000_000)).unwrap_err().to_string();
        assert!(
            e.contains("n_var = 1000000000 exceeds the limit of 100000"),
            "{e}"
        );
        assert!(e.contains("`--limit variables=N`"), "{e}");
        // The default n_var of a many-objective DTLZ counts too.
        let limits = ProblemLimits {
            max_n_var: 50,
            max_n_obj: 1000,
        };
        let e = lookup_with("DTLZ2:60", None, &limits)
            .unwrap_err()
            .to_string();
        assert!(e.contains("n_var = 69 exceeds the limit of 50"), "{e}");
        // Raised limits accept what the defaults refuse.
        assert!(lookup("DTLZ2:150", None).is_err());
        let raised = ProblemLimits {
            max_n_obj: 200,
            ..ProblemLimits::default()
        };
        assert_eq!(
            lookup_with("DTLZ2:150", None, &raised).unwrap().n_obj(),
            150
        );
        assert_eq!(
            lookup_with("ZDT1", Some(100_000), &raised).unwrap().n_var(),
            100_000
        );
    }

    #[test]
    fn natural_fronts_have_the_documented_sizes() {
        assert_eq!(
            lookup("UF5", None).unwrap().natural_reference_front().len(),
            21
        );
        assert_eq!(
            lookup("UF9", None).unwrap().natural_reference_front().len(),
            10_000
        );
        assert_eq!(
            lookup("ZDT3", None)
                .unwrap()
                .natural_reference_front()
                .len(),
            1000
        );
        // C(139 + 2, 2) = 9870 ≤ 10000 < C(142, 2) = 10011.
        assert_eq!(
            lookup("DTLZ2", None)
                .unwrap()
                .natural_reference_front()
                .len(),
            9870
        );
    }
}
