//! Bit-identity guard for the `Algorithm` trait rework (issue 12 item 4): every algorithm of the
//! catalogue, run with a fixed seed and budget on UF1, UF8 and a constrained problem, must produce the same final population, Pareto
//! set, iteration count, history (wall times aside) and observer calls as the engine did before the executor took
//! over the lifecycle. The expected fingerprints were recorded with the engine at commit
//! `ae7935a` (the trait with `is_initialized`/`iteration`); a change that moves a single bit of
//! any run changes its fingerprint.

use moo::algorithms::registry::{by_name, lookup, names, AlgorithmOptions};
use moo::executor::RunResult;
use moo::observer::{Observer, Progress};
use moo::testing::BinhKorn;
use moo::{Bounds, Evaluation, Executor, Problem, Solution, Termination};

/// Sum of two spheres on `[-5, 5]³`: the single-objective algorithms' problem.
struct SphereSum {
    bounds: Bounds,
}

impl Problem for SphereSum {
    fn name(&self) -> &str {
        "sphere-sum"
    }
    fn n_obj(&self) -> usize {
        1
    }
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn evaluate(&self, x: &[f64], out: &mut Evaluation) {
        let f1: f64 = x.iter().map(|v| v * v).sum();
        let f2: f64 = x.iter().map(|v| (v - 2.0) * (v - 2.0)).sum();
        out.objectives[0] = f1 + f2;
    }
}

/// FNV-1a over 64-bit words.
#[derive(Default)]
struct Fnv(u64);

impl Fnv {
    fn word(&mut self, w: u64) {
        if self.0 == 0 {
            self.0 = 0xcbf2_9ce4_8422_2325;
        }
        for b in w.to_le_bytes() {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    fn floats(&mut self, v: &[f64]) {
        self.word(v.len() as u64);
        for x in v {
            self.word(x.to_bits());
        }
    }
    fn solutions(&mut self, set: &[Solution]) {
        self.word(set.len() as u64);
        for s in set {
            self.floats(&s.x);
            self.floats(&s.objectives);
            self.floats(&s.constraints);
        }
    }
}

fn fingerprint(r: &RunResult, seen: &[(usize, usize, usize)]) -> u64 {
    let mut h = Fnv::default();
    h.solutions(&r.population);
    h.solutions(&r.pareto_set);
    h.word(r.evaluations as u64);
    h.word(r.iterations as u64);
    h.word(r.max_iterations as u64);
    h.word(r.seeded as u64);
    h.word(r.stopped_by as u64);
    for row in &r.history {
        h.word(row.iteration as u64);
        h.word(row.evaluations as u64);
        h.word(row.pareto_set_size as u64);
        h.floats(&row.ideal_point);
    }
    // what an observer is shown: (iteration, evaluations, Pareto-set size) per call
    h.word(seen.len() as u64);
    for &(i, e, p) in seen {
        h.word(i as u64);
        h.word(e as u64);
        h.word(p as u64);
    }
    h.0
}

/// Records every `on_start`/`on_iteration` call.
#[derive(Default)]
struct Seen(Vec<(usize, usize, usize)>);

impl Observer for Seen {
    fn on_start(&mut self, p: &Progress<'_>) {
        self.0
            .push((p.iteration, p.evaluations, p.pareto_set.len()));
    }
    fn on_iteration(&mut self, p: &Progress<'_>) {
        self.0
            .push((p.iteration, p.evaluations, p.pareto_set.len()));
    }
}

/// The three runs of one algorithm: (problem, evaluation budget, threads). Multi-objective
/// algorithms run on UF1 (M = 2), UF8 (M = 3) and the constrained Binh-Korn problem; the
/// single-objective ones on a sphere sum. 1,037 evaluations cut the last batch.
fn cases(single: bool) -> [(&'static str, usize, usize); 3] {
    if single {
        [
            ("sphere", 1000, 1),
            ("sphere", 1037, 2),
            ("sphere", 1500, 1),
        ]
    } else {
        [("UF1", 1000, 1), ("UF8", 1037, 2), ("binh-korn", 1000, 1)]
    }
}

fn run(name: &str, problem: &str, evaluations: usize, threads: usize) -> u64 {
    let options = AlgorithmOptions {
        population: 20,
        ..AlgorithmOptions::default()
    };
    let algorithm = by_name(name, &options).unwrap();
    let problem: Box<dyn Problem> = match problem {
        "sphere" => Box::new(SphereSum {
            bounds: Bounds::uniform(3, -5.0, 5.0).unwrap(),
        }),
        "binh-korn" => Box::new(BinhKorn::new()),
        uf => Box::new(benchmarks::lookup(uf, None).unwrap()),
    };
    let mut seen = Seen::default();
    let r = Executor::new(problem.as_ref(), algorithm)
        .seed(11)
        .threads(Some(threads))
        .termination(Termination::MaxEvaluations(evaluations))
        .observe(&mut seen)
        .run()
        .unwrap();
    assert_eq!(r.evaluations, evaluations, "{name} on {}", r.problem);
    fingerprint(&r, &seen.0)
}

/// Per algorithm, the fingerprints of its three [`cases`], recorded at commit `ae7935a`.
const EXPECTED: &[(&str, [u64; 3])] = &[
    (
        "pvde-mojs",
        [0x72e7e781d6de2a0c, 0xe48e979f3578bd25, 0x733d938bda5e6891],
    ),
    (
        "pvde-mojs-grid",
        [0xff660f273860fc1a, 0x54162da4bd7e8e41, 0x4612f24291c07f91],
    ),
    (
        "pvde-mojs-off",
        [0x0ff819e957e600ee, 0xf4da37013f0a469e, 0x9af96bb2f5e35c7a],
    ),
    (
        "pvde-mojs-clamp",
        [0x29fcf50c32c6f7c0, 0x5050ede6f0666d03, 0x7944b4f20cdd966d],
    ),
    (
        "pvde-mojs-plus",
        [0xb938bb0ef50d5188, 0xa28a4911843bca93, 0xc871c64f5b5569c9],
    ),
    (
        "mojs",
        [0xf95cdf19ac68681a, 0x1144cac7276b65c8, 0xc6ca0fb904967dd4],
    ),
    (
        "mojs-tuned",
        [0xdce66fd388f2a991, 0x97d64e7c456abbde, 0x2f8e3b1897792d9b],
    ),
    (
        "mopso",
        [0x035d3fc50aab03ab, 0xd9c37f875fefcc1d, 0x5e426ddab93c4152],
    ),
    (
        "mopso-coello",
        [0x2215dddaec984f4d, 0xe0b27e1602857d33, 0x7be2eb97323d79c9],
    ),
    (
        "nsga2",
        [0xeb9b115df78a4131, 0xa1e0f76e8af6dea6, 0x648894dbf986c93b],
    ),
    (
        "sms-emoa",
        [0x2d26d7a252e64c7b, 0x3e12e914f61bb37c, 0x5b99c6571e9ae94e],
    ),
    (
        "spea2",
        [0x2107ce407195601d, 0x1077c73f9bb8143f, 0x53cc12e9fdb77192],
    ),
    (
        "nsga3",
        [0x2763896b00968332, 0x463b5e1609a13410, 0x96b89eeff66067ef],
    ),
    (
        "js",
        [0x99e69de99b091b1c, 0x01548dfa7e806aef, 0x9b15d9c77e28df15],
    ),
    (
        "moead-dra",
        [0x729436711f874103, 0x5f8d578cb9342804, 0x951d511562ba7b48],
    ),
    (
        "moead",
        [0xad511b12041be8f7, 0x46cbf4ac7496d55c, 0xf5fac45e4232c50f],
    ),
    (
        "js-moead",
        [0x920f233874160fe0, 0x04ff448f366218c0, 0x8fde93763e8af584],
    ),
    (
        "js-moead-v1",
        [0x392edc47a7e80b41, 0xc9e823dd74f42f6a, 0xb000236a9beb5f21],
    ),
    (
        "js-moead-nosbx",
        [0x8e1e91cb77effa1a, 0x51ce015afcf75d5d, 0xcd1c4fb1772a1376],
    ),
    (
        "js-moead-report",
        [0x5e714a289ee2a647, 0xa8fa11feef9d19ec, 0x46fc108000d920d3],
    ),
    (
        "js-moead-fixed",
        [0x920f233874160fe0, 0x04ff448f366218c0, 0x8fde93763e8af584],
    ),
    (
        "js-moead-uniform",
        [0xd22ceec0f7f478ef, 0xbd2cdabc10795015, 0x22a8f9b752c66475],
    ),
    (
        "js-moead-de",
        [0x5460b883cbcbdd1f, 0xa2a5c476ad62028c, 0xe01859cc76f2c373],
    ),
    (
        "js-moead-nodra",
        [0xf36ef53ef57fad0c, 0x74085ecf1a10acaf, 0x4838aaece87e99c3],
    ),
    (
        "js-moead-eta20",
        [0x7770608056da043a, 0x28090afeb3fec5e8, 0x7607471ef64c711a],
    ),
    (
        "js-moead-c5",
        [0x8f4cf9abda52b009, 0x3ed9a2d17861dd02, 0xc68f88772529b105],
    ),
    (
        "js-moead-delta9",
        [0xacc32eca1407929b, 0x80f7ac159b2db3f7, 0x9f07799fef7405d8],
    ),
    (
        "js-moead-t20",
        [0xe0df2fa535d26365, 0x2d654149bbb6aef1, 0x00d94f96d01937c4],
    ),
    (
        "random-search",
        [0xab76c157921eccbd, 0x79338c19fcdcfac3, 0x22b6f696b89caed3],
    ),
];

#[test]
fn every_algorithm_reproduces_its_recorded_runs_bit_for_bit() {
    let mut table = String::new();
    let mut wrong = Vec::new();
    for name in names() {
        let single = lookup(name).unwrap().is_single_objective();
        let got = cases(single).map(|(problem, e, t)| run(name, problem, e, t));
        table.push_str(&format!(
            "    (\"{name}\", [{:#018x}, {:#018x}, {:#018x}]),\n",
            got[0], got[1], got[2]
        ));
        match EXPECTED.iter().find(|e| e.0 == name) {
            Some(&(_, expected)) if expected == got => {}
            _ => wrong.push(name),
        }
    }
    assert!(
        wrong.is_empty(),
        "runs changed for {wrong:?}; fingerprints now:\n{table}"
    );
}
