//! Spherical-vector path encoding (spec `uav-model.md` §2, paper §4.1, SPSO's
//! `SphericalToCart.m`): bounds, decoding with per-node repair, and the inverse encoding.
//!
//! The decision vector is interleaved per free node, `(ρ_1, ψ_1, φ_1, ρ_2, ψ_2, φ_2, …)`.
//! Node `j` is node `j−1` (already repaired) plus
//! `(ρ cos ψ sin φ, ρ cos ψ cos φ, ρ sin ψ)`, with ψ the elevation and φ measured from the
//! frame's +y axis towards +x; the third component changes the height above ground. Each node is
//! then clamped: x, y into the pixel-centre box, AGL into the altitude band.
//!
//! The products are evaluated left to right (`x + ρ·cos ψ·sin φ`) in IEEE double, which is what
//! makes SPSO's decoded nodes reproducible bit for bit (oracle README "Decoding").

use crate::config::{AltitudeBand, PlanPoint};
use crate::ModelError;
use moo::Bounds;
use std::f64::consts::{FRAC_PI_4, PI};

/// Where the azimuth cone `[φ0 − π/4, φ0 + π/4]` is centred (spec §2).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AzimuthCentre {
    /// `φ0 = atan2(Δx, Δy)`: the true bearing of the goal under the "+y towards +x" convention.
    TrueBearing,
    /// SPSO's `φ0 = atan2(Δy, Δx)`: an angle from +x used as the centre of an azimuth measured
    /// from +y — the mis-centred cone the parity model keeps.
    SpsoMiscentred,
}

/// The horizontal clamp box of the problem frame (pixel centres), in frame units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClampBox {
    /// Smallest x.
    pub x_min: f64,
    /// Largest x.
    pub x_max: f64,
    /// Smallest y.
    pub y_min: f64,
    /// Largest y.
    pub y_max: f64,
}

/// The encoding of one problem: start, goal, node count, bounds and repair box.
#[derive(Debug, Clone, PartialEq)]
pub struct SphericalEncoding {
    start: PlanPoint,
    goal: PlanPoint,
    n_nodes: usize,
    rho_max: f64,
    phi0_rad: f64,
    clamp: ClampBox,
    band: AltitudeBand,
    half_width_rad: f64,
}

impl SphericalEncoding {
    /// The encoding between `start` and `goal` with `n_nodes` free nodes.
    ///
    /// `ρ_max = 2‖goal − start‖/n` with the 3-D norm of (Δx, Δy, ΔAGL) in frame units.
    pub fn new(
        start: PlanPoint,
        goal: PlanPoint,
        n_nodes: usize,
        clamp: ClampBox,
        band: AltitudeBand,
        centre: AzimuthCentre,
    ) -> Self {
        let dx = goal.x - start.x;
        let dy = goal.y - start.y;
        let dz = goal.agl_m - start.agl_m;
        let rho_max = 2.0 * (dx * dx + dy * dy + dz * dz).sqrt() / n_nodes.max(1) as f64;
        let phi0_rad = match centre {
            AzimuthCentre::TrueBearing => dx.atan2(dy),
            AzimuthCentre::SpsoMiscentred => dy.atan2(dx),
        };
        Self {
            start,
            goal,
            n_nodes,
            rho_max,
            phi0_rad,
            clamp,
            band,
            half_width_rad: FRAC_PI_4,
        }
    }

    /// The same encoding with the azimuth cone `φ0 ± half_width_rad` instead of the paper's
    /// `± π/4` (scenario `[encoding] azimuth_half_width_deg`; callers validate the range).
    pub fn with_azimuth_half_width(mut self, half_width_rad: f64) -> Self {
        self.half_width_rad = half_width_rad;
        self
    }

    /// Half-width of the azimuth cone, radians.
    pub fn azimuth_half_width_rad(&self) -> f64 {
        self.half_width_rad
    }

    /// Number of free nodes n.
    pub fn n_nodes(&self) -> usize {
        self.n_nodes
    }
    /// Largest step length ρ_max (frame units).
    pub fn rho_max(&self) -> f64 {
        self.rho_max
    }
    /// Centre of the azimuth cone φ0 (radians).
    pub fn phi0_rad(&self) -> f64 {
        self.phi0_rad
    }
    /// The repair box.
    pub fn clamp_box(&self) -> ClampBox {
        self.clamp
    }
    /// The altitude band (metres AGL).
    pub fn band(&self) -> AltitudeBand {
        self.band
    }
    /// Start point.
    pub fn start(&self) -> PlanPoint {
        self.start
    }
    /// Goal point.
    pub fn goal(&self) -> PlanPoint {
        self.goal
    }

    /// The search box: per node `ρ ∈ [0, ρ_max]`, `ψ ∈ [−π/4, π/4]`,
    /// `φ ∈ [φ0 − π/4, φ0 + π/4]`, interleaved.
    pub fn bounds(&self) -> Result<Bounds, ModelError> {
        let mut lo = Vec::with_capacity(3 * self.n_nodes);
        let mut hi = Vec::with_capacity(3 * self.n_nodes);
        for _ in 0..self.n_nodes {
            lo.extend([0.0, -FRAC_PI_4, self.phi0_rad - self.half_width_rad]);
            hi.extend([self.rho_max, FRAC_PI_4, self.phi0_rad + self.half_width_rad]);
        }
        Bounds::new(lo, hi).map_err(|e| ModelError::field("bounds", e, "a valid decision box"))
    }

    /// Decodes `x` (length 3n, any finite or non-finite values) into the n free nodes,
    /// repairing each node before building the next (spec §2). `nodes.len()` must be n.
    ///
    /// A NaN coordinate is repaired to the box's lower edge, as MATLAB's `max` (and Rust's
    /// `f64::max`) ignore NaN.
    pub fn decode_into(&self, x: &[f64], nodes: &mut [PlanPoint]) {
        debug_assert_eq!(x.len(), 3 * self.n_nodes);
        debug_assert_eq!(nodes.len(), self.n_nodes);
        let c = self.clamp;
        let mut prev = self.start;
        for (node, v) in nodes.iter_mut().zip(x.chunks_exact(3)) {
            let (r, psi, phi) = (v[0], v[1], v[2]);
            let (sin_psi, cos_psi) = psi.sin_cos();
            let (sin_phi, cos_phi) = phi.sin_cos();
            let xn = prev.x + r * cos_psi * sin_phi;
            let yn = prev.y + r * cos_psi * cos_phi;
            let zn = prev.agl_m + r * sin_psi;
            prev = PlanPoint {
                x: xn.max(c.x_min).min(c.x_max),
                y: yn.max(c.y_min).min(c.y_max),
                agl_m: zn.max(self.band.h_min_m).min(self.band.h_max_m),
            };
            *node = prev;
        }
    }

    /// Allocating form of [`Self::decode_into`].
    pub fn decode(&self, x: &[f64]) -> Vec<PlanPoint> {
        let mut nodes = vec![self.start; self.n_nodes];
        self.decode_into(x, &mut nodes);
        nodes
    }

    /// The decision vector whose decoding is `nodes`, where defined: every node inside the
    /// clamp box and the band (so decoding does not repair it). A zero step gets ψ = 0 and
    /// φ = φ0; a vertical step gets φ = φ0; otherwise φ is taken in `[φ0 − π, φ0 + π)`.
    /// ρ may exceed ρ_max (out-of-bounds values are legal decoder input).
    pub fn encode(&self, nodes: &[PlanPoint]) -> Result<Vec<f64>, ModelError> {
        if nodes.len() != self.n_nodes {
            return Err(ModelError::field(
                "nodes",
                format!("{} nodes", nodes.len()),
                format!("n = {} nodes", self.n_nodes),
            ));
        }
        let c = self.clamp;
        let mut out = Vec::with_capacity(3 * self.n_nodes);
        let mut prev = self.start;
        for (j, p) in nodes.iter().enumerate() {
            let inside = p.x >= c.x_min
                && p.x <= c.x_max
                && p.y >= c.y_min
                && p.y <= c.y_max
                && p.agl_m >= self.band.h_min_m
                && p.agl_m <= self.band.h_max_m;
            if !inside {
                return Err(ModelError::field(
                    format!("nodes[{j}]"),
                    format!("({}, {}, {} m AGL)", p.x, p.y, p.agl_m),
                    format!(
                        "inside x [{}, {}], y [{}, {}], AGL [{}, {}]",
                        c.x_min, c.x_max, c.y_min, c.y_max, self.band.h_min_m, self.band.h_max_m
                    ),
                ));
            }
            let (dx, dy, dz) = (p.x - prev.x, p.y - prev.y, p.agl_m - prev.agl_m);
            let horizontal = dx.hypot(dy);
            let rho = horizontal.hypot(dz);
            let psi = dz.atan2(horizontal);
            let phi = if horizontal == 0.0 {
                self.phi0_rad
            } else {
                let raw = dx.atan2(dy);
                // The representative in [φ0 − π, φ0 + π), nearest the cone.
                raw - 2.0 * PI * ((raw - self.phi0_rad + PI) / (2.0 * PI)).floor()
            };
            out.extend([rho, psi, phi]);
            prev = *p;
        }
        Ok(out)
    }
}
