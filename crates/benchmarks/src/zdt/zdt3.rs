//! ZDT3: `f1 = x1`, `g` as ZDT1,
//! `f2 = g (1 − √(f1/g) − (f1/g) sin(10πf1))`.
//!
//! On `g = 1` the image is the curve `h(t) = 1 − √t − t sin(10πt)`,
//! `t ∈ [0, 1]`, but only the parts where `h` reaches a new running minimum
//! are Pareto-optimal: five disconnected pieces. They are computed here, not
//! tabulated: each piece ends at a local minimum of `h` (a root of `h'`)
//! and starts where the descending branch crosses the previous piece's end
//! value (found by bisection). The result matches the bounds pymoo
//! tabulates (`[0, 0.0830015349]`, …, `[0.8233317983, 0.8518328654]`).

use std::f64::consts::PI;

pub(super) fn evaluate(x: &[f64], f: &mut [f64]) {
    let f1 = x[0];
    let g = super::linear_g(x);
    let ratio = f1 / g;
    f[0] = f1;
    f[1] = g * (1.0 - ratio.sqrt() - ratio * (10.0 * PI * f1).sin());
}

fn h(t: f64) -> f64 {
    1.0 - t.sqrt() - t * (10.0 * PI * t).sin()
}

fn h_slope(t: f64) -> f64 {
    -0.5 / t.sqrt() - (10.0 * PI * t).sin() - 10.0 * PI * t * (10.0 * PI * t).cos()
}

/// A root of `fun` in `[lo, hi]` where `fun(lo)` and `fun(hi)` differ in
/// sign, to full f64 resolution.
fn bisect(fun: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let lo_negative = fun(lo) < 0.0;
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if (fun(mid) < 0.0) == lo_negative {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The `f1` intervals `[start, end]` of the five Pareto-optimal pieces, in
/// increasing order. Each `start` after the first has the same `f2` as the
/// previous piece's end, so it is itself weakly dominated; the fronts
/// below therefore leave it out.
pub fn zdt3_front_pieces() -> Vec<(f64, f64)> {
    const STEPS: usize = 20_000;
    // Stationary points of h on (0, 1]: minima where h' goes − → +,
    // maxima where it goes + → −. h' → −∞ at 0⁺, so the scan starts just
    // after 0; the grid is far finer than the 0.2-wide oscillation.
    let mut minima = Vec::new();
    let mut maxima = Vec::new();
    let mut t_prev = 1.0 / STEPS as f64;
    let mut s_prev = h_slope(t_prev);
    for i in 2..=STEPS {
        let t = i as f64 / STEPS as f64;
        let s = h_slope(t);
        if s_prev < 0.0 && s >= 0.0 {
            minima.push(bisect(h_slope, t_prev, t));
        } else if s_prev > 0.0 && s <= 0.0 {
            maxima.push(bisect(h_slope, t_prev, t));
        }
        t_prev = t;
        s_prev = s;
    }
    if s_prev < 0.0 {
        // Still descending at t = 1: the boundary is a candidate end.
        minima.push(1.0);
    }

    let mut pieces = Vec::new();
    let mut best = f64::INFINITY;
    for &end in &minima {
        let value = h(end);
        if value >= best {
            continue;
        }
        // h is decreasing from the last maximum before `end` down to `end`.
        let start = match maxima.iter().rev().find(|&&m| m < end) {
            None => 0.0,
            Some(&peak) if h(peak) <= best => peak,
            Some(&peak) => bisect(|t| h(t) - best, peak, end),
        };
        pieces.push((start, end));
        best = value;
    }
    pieces
}

/// Exactly `n` mutually non-dominated points of the ZDT3 front, spread over
/// the pieces in proportion to their `f1` length (largest remainder) and
/// evenly in `f1` within a piece: the first piece includes both ends, the
/// others exclude their (weakly dominated) start and include their end.
pub(super) fn front(n: usize) -> Vec<Vec<f64>> {
    let pieces = zdt3_front_pieces();
    let lengths: Vec<f64> = pieces.iter().map(|(a, b)| b - a).collect();
    let total: f64 = lengths.iter().sum();
    let quotas: Vec<f64> = lengths.iter().map(|l| n as f64 * l / total).collect();
    let mut counts: Vec<usize> = quotas.iter().map(|q| q.floor() as usize).collect();
    let mut by_remainder: Vec<usize> = (0..pieces.len()).collect();
    by_remainder.sort_by(|&a, &b| {
        let ra = quotas[a] - quotas[a].floor();
        let rb = quotas[b] - quotas[b].floor();
        rb.total_cmp(&ra).then(a.cmp(&b))
    });
    let assigned: usize = counts.iter().sum();
    for &k in by_remainder.iter().take(n - assigned) {
        counts[k] += 1;
    }

    let mut out = Vec::with_capacity(n);
    for (k, (&(start, end), &count)) in pieces.iter().zip(&counts).enumerate() {
        for i in 0..count {
            let t = if k == 0 {
                if count == 1 {
                    start
                } else {
                    start + (end - start) * i as f64 / (count - 1) as f64
                }
            } else {
                start + (end - start) * (i + 1) as f64 / count as f64
            };
            out.push(vec![t, h(t)]);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pieces_match_the_published_bounds() {
        // pymoo's ZDT3 region table (10 significant digits). Its second
        // start, 0.182228780, is 5e-8 above the true crossing
        // 0.1822287280 (h there is already 2.9e-7 below the first piece's
        // end value), hence 1e-7 rather than 1e-9.
        let published = [
            (0.0, 0.0830015349),
            (0.182228780, 0.2577623634),
            (0.4093136748, 0.4538821041),
            (0.6183967944, 0.6525117038),
            (0.8233317983, 0.8518328654),
        ];
        let pieces = zdt3_front_pieces();
        assert_eq!(pieces.len(), published.len());
        for ((a, b), (pa, pb)) in pieces.iter().zip(published) {
            assert!((a - pa).abs() < 1e-7, "start {a} vs {pa}");
            assert!((b - pb).abs() < 1e-9, "end {b} vs {pb}");
        }
    }

    #[test]
    fn front_has_exactly_n_points_on_the_curve() {
        let pieces = zdt3_front_pieces();
        for window in pieces.windows(2) {
            // Each later piece starts at the previous piece's end value.
            assert!((h(window[1].0) - h(window[0].1)).abs() < 1e-14);
        }
        for n in [1, 2, 5, 7, 100, 1000] {
            let f = front(n);
            assert_eq!(f.len(), n);
            for p in &f {
                assert!((p[1] - h(p[0])).abs() < 1e-15);
            }
        }
    }
}
