//! Lévy-flight steps by Mantegna's algorithm (Mantegna 1994; Yang,
//! *Nature-Inspired Optimization Algorithms*, 2014, ch. 3), as MOJS uses them
//! (`algorithms.md` §2, "Lévy step"):
//!
//! `σ_u = [Γ(1+β) sin(πβ/2) / (Γ((1+β)/2) β 2^{(β−1)/2})]^{1/β}`
//! (0.6966 for β = 1.5), `u ~ N(0, σ_u²)`, `v ~ N(0, 1)` per component, and
//! the step `L = scale · u / |v|^{1/β}` (MOJS: β = 1.5, scale 0.01).
//!
//! `std` has no stable Γ, so [`gamma`] is a Lanczos approximation (g = 7,
//! 9 terms; relative error ~1e-15 on the arguments used here), and normal
//! draws use the Box–Muller transform so that the step is a fixed function
//! of the caller's stream (no dependency on a distribution crate's
//! algorithm choice).

use std::f64::consts::PI;

use rand::Rng;

use crate::error::MooError;

const LANCZOS_G: f64 = 7.0;
const LANCZOS: [f64; 9] = [
    0.999_999_999_999_809_9,
    676.520_368_121_885_1,
    -1_259.139_216_722_402_8,
    771.323_428_777_653_1,
    -176.615_029_162_140_6,
    12.507_343_278_686_905,
    -0.138_571_095_265_720_12,
    9.984_369_578_019_572e-6,
    1.505_632_735_149_311_6e-7,
];

/// The Gamma function Γ(x) for real x (Lanczos; reflection for x < 0.5).
///
/// ```
/// use moo::algorithms::operators::levy::gamma;
/// assert!((gamma(5.0) - 24.0).abs() < 1e-12);
/// assert!((gamma(0.5) - std::f64::consts::PI.sqrt()).abs() < 1e-14);
/// ```
pub fn gamma(x: f64) -> f64 {
    if x < 0.5 {
        return PI / ((PI * x).sin() * gamma(1.0 - x));
    }
    let x = x - 1.0;
    let mut a = LANCZOS[0];
    for (i, &c) in LANCZOS.iter().enumerate().skip(1) {
        a += c / (x + i as f64);
    }
    let t = x + LANCZOS_G + 0.5;
    (2.0 * PI).sqrt() * t.powf(x + 0.5) * (-t).exp() * a
}

/// Mantegna's `σ_u` for the stability index `beta`.
///
/// ```
/// use moo::algorithms::operators::levy::mantegna_sigma;
/// assert!((mantegna_sigma(1.5) - 0.6966).abs() < 5e-5);
/// ```
pub fn mantegna_sigma(beta: f64) -> f64 {
    let num = gamma(1.0 + beta) * (PI * beta / 2.0).sin();
    let den = gamma((1.0 + beta) / 2.0) * beta * 2f64.powf((beta - 1.0) / 2.0);
    (num / den).powf(1.0 / beta)
}

/// A standard normal draw (Box–Muller; two uniforms per draw).
pub fn standard_normal<R: Rng + ?Sized>(rng: &mut R) -> f64 {
    // 1 − U[0,1) lies in (0, 1], so the logarithm is finite.
    let u1 = 1.0 - rng.random::<f64>();
    let u2: f64 = rng.random();
    (-2.0 * u1.ln()).sqrt() * (2.0 * PI * u2).cos()
}

/// A Lévy-step generator with fixed stability index and scale.
///
/// ```
/// use moo::algorithms::operators::levy::Levy;
/// use moo::rng::{Purpose, RngStreams};
/// let levy = Levy::new(1.5, 0.01).unwrap();
/// let mut rng = RngStreams::new(1).stream(1, 0, Purpose::Move);
/// let mut steps = [0.0; 8];
/// levy.fill(&mut rng, &mut steps);
/// assert!(steps.iter().all(|s| s.is_finite()));
/// assert!(Levy::new(2.5, 0.01).is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Levy {
    beta: f64,
    scale: f64,
    sigma_u: f64,
}

impl Levy {
    /// Steps of stability index `beta ∈ (0, 2]` scaled by `scale > 0`.
    pub fn new(beta: f64, scale: f64) -> Result<Self, MooError> {
        let invalid = |name: &str, value: f64, expected: &str| MooError::InvalidParameter {
            algorithm: "levy".into(),
            name: name.into(),
            value: value.to_string(),
            expected: expected.into(),
        };
        if !(beta > 0.0 && beta <= 2.0) {
            return Err(invalid("beta", beta, "a stability index in (0, 2]"));
        }
        if !(scale.is_finite() && scale > 0.0) {
            return Err(invalid("scale", scale, "a finite scale > 0"));
        }
        Ok(Self {
            beta,
            scale,
            sigma_u: mantegna_sigma(beta),
        })
    }

    /// MOJS's setting: β = 1.5, scale 0.01.
    pub fn mojs() -> Self {
        Self::new(1.5, 0.01).expect("constant parameters are valid")
    }

    /// The stability index β.
    pub fn beta(&self) -> f64 {
        self.beta
    }

    /// Mantegna's `σ_u` for this β.
    pub fn sigma_u(&self) -> f64 {
        self.sigma_u
    }

    /// One step `scale · u / |v|^{1/β}`.
    pub fn step<R: Rng + ?Sized>(&self, rng: &mut R) -> f64 {
        let u = self.sigma_u * standard_normal(rng);
        let mut v = standard_normal(rng);
        // v = 0 has probability ~0 but would give ±∞ (or NaN with u = 0).
        while v == 0.0 {
            v = standard_normal(rng);
        }
        self.scale * u / v.abs().powf(1.0 / self.beta)
    }

    /// Fills `out` with independent steps.
    pub fn fill<R: Rng + ?Sized>(&self, rng: &mut R, out: &mut [f64]) {
        for s in out {
            *s = self.step(rng);
        }
    }
}
