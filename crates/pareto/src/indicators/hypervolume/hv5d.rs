//! Exact 5-D hypervolume by one more dimension sweep: over `f5`, with the
//! exclusive 4-D contribution of each point computed by the 4-D sweep
//! ([`super::hv4d`]) — the scheme of Fonseca, Paquete, López-Ibáñez (FPL,
//! CEC 2006) one level above its base case (`algorithms.md` §6.5, M = 5).
//!
//! Points are visited in ascending `f5` (ties: smaller `f1 + … + f4` first).
//! `HV5 = Σ_p c(p) · (r5 − p5)`, where `c(p)` is the 4-D volume p's
//! projection adds to the projections `S` seen before it:
//! `c(p) = λ([p, r]) − HV4({max(p, q) : q ∈ S})`. `S` keeps only the
//! non-dominated projections (a point weakly dominated by `S` adds nothing
//! and is not kept; points p dominates are dropped), sorted by `f4`, so the
//! limit set arrives in the 4-D sweep order without a full sort: only the
//! leading run that ties at `f4 = p4` is ordered by its tie-break key.
//! Time `O(n · T4(s))` for `s = max |S|`, i.e. `O(n³ log n)` worst case;
//! memory `O(n)`.

use super::hv4d::{order_bits, sweep, VEC_STAIRS_MAX};

/// HV of `points` (row-major, 5 values a row), every row strictly
/// dominating `r`.
pub(crate) fn hv5d(points: &[f64], r: &[f64]) -> f64 {
    let mut keyed: Vec<(u128, [f64; 5])> = points
        .chunks_exact(5)
        .map(|p| {
            let tie = order_bits(p[0] + p[1] + p[2] + p[3]);
            let key = (u128::from(order_bits(p[4])) << 64) | u128::from(tie);
            (key, [p[0], p[1], p[2], p[3], p[4]])
        })
        .collect();
    keyed.sort_unstable_by_key(|&(key, _)| key);
    let sub_r = &r[..4];
    let mut front: Vec<[f64; 4]> = Vec::new();
    let mut limit: Vec<(u64, [f64; 4])> = Vec::new();
    let mut rows: Vec<[f64; 4]> = Vec::new();
    let mut volume = 0.0;
    for (_, p) in &keyed {
        let p4 = [p[0], p[1], p[2], p[3]];
        let weakly_dominated = front
            .iter()
            .any(|q| q[0] <= p4[0] && q[1] <= p4[1] && q[2] <= p4[2] && q[3] <= p4[3]);
        if weakly_dominated {
            continue;
        }
        let inclusive: f64 = p4.iter().zip(sub_r).map(|(p, r)| r - p).product();
        // The limit points of the q with q4 ≤ p4 all tie at f4 = p4 and lead
        // the list; order that run by the 4-D sweep's tie-break.
        let ties = front.partition_point(|q| q[3] <= p4[3]);
        limit.clear();
        limit.extend(front[..ties].iter().map(|q| {
            let m = [p4[0].max(q[0]), p4[1].max(q[1]), p4[2].max(q[2]), p4[3]];
            (order_bits(m[0] + m[1] + m[2]), m)
        }));
        limit.sort_unstable_by_key(|&(key, _)| key);
        rows.clear();
        rows.extend(limit.iter().map(|&(_, m)| m));
        rows.extend(
            front[ties..]
                .iter()
                .map(|q| [p4[0].max(q[0]), p4[1].max(q[1]), p4[2].max(q[2]), q[3]]),
        );
        let covered = if rows.is_empty() {
            0.0
        } else {
            sweep(&rows, sub_r, VEC_STAIRS_MAX)
        };
        volume += (inclusive - covered) * (r[4] - p[4]);
        let dominated =
            |q: &[f64; 4]| p4[0] <= q[0] && p4[1] <= q[1] && p4[2] <= q[2] && p4[3] <= q[3];
        let from = front.partition_point(|q| q[3] < p4[3]);
        if front[from..].iter().any(dominated) {
            front.retain(|q| !dominated(q));
        }
        let at = front.partition_point(|q| q[3] <= p4[3]);
        front.insert(at, p4);
    }
    volume
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn by_hand() {
        let r = [1.0; 5];
        assert_eq!(hv5d(&[0.5; 5], &r), 0.03125);
        // |p| = 0.5^5, |q| = 0.25^4, |p ∩ q| = 0.5 · 0.25^4
        let pq = [0.5, 0.5, 0.5, 0.5, 0.5, 0.0, 0.75, 0.75, 0.75, 0.75];
        let expected = 0.03125 + 0.00390625 - 0.001953125;
        assert_eq!(hv5d(&pq, &r), expected);
        let mut more = pq.to_vec();
        more.extend_from_slice(&[0.5, 0.5, 0.5, 0.5, 0.5, 0.6, 0.6, 0.6, 0.6, 0.6]);
        assert_eq!(hv5d(&more, &r), expected);
        assert_eq!(hv5d(&[], &r), 0.0);
    }
}
