//! Terrain-aware seeds for the path problem (issue 14, item 2): initial decision vectors that
//! already avoid the fire, handed to every optimizer through [`moo::Problem::seeds`].
//!
//! - **line**: the straight start → goal line with `n` evenly spaced free nodes;
//! - **graph**: Theta* (Nash, Daniel, Koenig & Felner 2007, "Theta*: Any-angle path planning on
//!   grids", AAAI; Algorithm 2, "Basic Theta*") on a coarse grid of the map (at most 512 × 512
//!   cells, never finer than the DEM, nor than a third of the smallest threat radius needs),
//!   threats inflated by `R + D + S` plus a quarter of the mean threat radius (room to round the
//!   corners) plus half a grid cell (spec `uav-model.md` §3a F2: such a path has F2 = 0 and a zero
//!   threat amount); when no corridor clears that, the search is repeated with `R + D + S`, then
//!   `R + D` (the collision limit), plus the half cell.
//!   Line of sight is tested exactly against the inflated discs (point–segment distance), the
//!   cost is the planar length. A start or goal inside an inflated disc is joined from the nearest
//!   free cell. **Diverse alternatives**: each next path is searched with the corridor of every
//!   earlier path blocked (discs of the corridor width along it, away from start and goal), so the
//!   seeds go around threat clusters on different sides.
//!
//! The corners of each path are rounded by circular arcs that stay inside the extra inflation
//! (an any-angle path turns sharply at a few corners; the turn limit is per node).
//! Each polyline is resampled by arc length to the UAV's `n` free nodes at mid-band height
//! (`(h_min + h_max)/2`, F3's optimum), raised where the ground between nodes would bring a
//! segment closer than `min_clearance_m` (+ 2 m) to the ground (within the band), encoded with
//! [`SphericalEncoding::encode`](crate::SphericalEncoding::encode) (spec §2). A vector outside the
//! problem's bounds (a heading outside the azimuth cone, a step longer than `ρ_max`) is rebuilt
//! node by node: each step aims from the *decoded* previous node at the target node and is
//! clamped into the box. A graph seed is kept only if its decoded path has a zero threat amount;
//! kept seeds are ordered by violation, then length.

use std::cmp::Reverse;
use std::collections::BinaryHeap;
use std::time::{Duration, Instant};

use moo::Problem;

use crate::config::{CostModel, PlanPoint};
use crate::objectives::ground_m;
use crate::problem::PathProblem;

/// Which seeds a [`PathProblem`] offers (scenario `[optimizer] seeding`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SeedingMode {
    /// No seeds: the paper-faithful, unseeded run.
    #[default]
    None,
    /// The straight line only.
    Line,
    /// Theta* paths (diverse alternatives), then the straight line.
    Graph,
}

impl SeedingMode {
    /// The names scenario files and the CLI use.
    pub const NAMES: [&'static str; 3] = ["none", "line", "graph"];

    /// Parses `none`, `line` or `graph`.
    pub fn parse(name: &str) -> Option<Self> {
        match name {
            "none" => Some(Self::None),
            "line" => Some(Self::Line),
            "graph" => Some(Self::Graph),
            _ => None,
        }
    }

    /// The mode's name.
    pub fn name(self) -> &'static str {
        match self {
            Self::None => "none",
            Self::Line => "line",
            Self::Graph => "graph",
        }
    }
}

/// What seeding produced for one problem.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SeedReport {
    /// The mode.
    pub mode: SeedingMode,
    /// Paths the graph search found (0 for `line`/`none`).
    pub graph_paths: usize,
    /// Seed vectors built.
    pub built: usize,
    /// Seed vectors kept (inside the bounds and, for graph seeds, free of threats).
    pub kept: usize,
    /// Graph search and encoding time.
    pub elapsed: Duration,
    /// Why seeding fell back to fewer (or no) seeds, when it did.
    pub warning: Option<String>,
}

/// Largest grid side of the graph search.
pub const MAX_GRID_CELLS: usize = 512;
/// Most graph paths (the best one and its alternatives).
pub const MAX_GRAPH_PATHS: usize = 4;

type Xy = (f64, f64);

/// A disc that a line of sight must not touch.
#[derive(Debug, Clone, Copy)]
struct Disc {
    x: f64,
    y: f64,
    r: f64,
}

fn seg_point_dist(a: Xy, b: Xy, p: Xy) -> f64 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let l2 = dx * dx + dy * dy;
    let t = if l2 > 0.0 {
        (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (qx, qy) = (a.0 + t * dx, a.1 + t * dy);
    ((p.0 - qx).powi(2) + (p.1 - qy).powi(2)).sqrt()
}

fn dist(a: Xy, b: Xy) -> f64 {
    ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt()
}

/// The coarse search grid over the clamp box.
struct Grid {
    nx: usize,
    ny: usize,
    x0: f64,
    y0: f64,
    hx: f64,
    hy: f64,
}

impl Grid {
    fn centre(&self, i: usize) -> Xy {
        let (c, r) = (i % self.nx, i / self.nx);
        (
            self.x0 + (c as f64 + 0.5) * self.hx,
            self.y0 + (r as f64 + 0.5) * self.hy,
        )
    }
    fn cell_of(&self, p: Xy) -> usize {
        let c = (((p.0 - self.x0) / self.hx).floor().max(0.0) as usize).min(self.nx - 1);
        let r = (((p.1 - self.y0) / self.hy).floor().max(0.0) as usize).min(self.ny - 1);
        r * self.nx + c
    }
}

fn clear(discs: &[Disc], a: Xy, b: Xy) -> bool {
    let (x_lo, x_hi) = (a.0.min(b.0), a.0.max(b.0));
    let (y_lo, y_hi) = (a.1.min(b.1), a.1.max(b.1));
    discs.iter().all(|d| {
        // A disc whose box misses the segment's box cannot touch the segment.
        d.x + d.r <= x_lo
            || d.x - d.r >= x_hi
            || d.y + d.r <= y_lo
            || d.y - d.r >= y_hi
            || seg_point_dist(a, b, (d.x, d.y)) >= d.r
    })
}

fn inside_any(discs: &[Disc], p: Xy) -> bool {
    discs.iter().any(|d| dist(p, (d.x, d.y)) < d.r)
}

/// The discs bucketed on a coarse uniform grid over their bounding boxes, so a line-of-sight test
/// looks only at the discs near the segment (a disc may sit in several buckets: testing it twice is
/// harmless).
struct DiscIndex<'a> {
    discs: &'a [Disc],
    x0: f64,
    y0: f64,
    bw: f64,
    bh: f64,
    nbx: usize,
    nby: usize,
    buckets: Vec<Vec<u32>>,
}

impl<'a> DiscIndex<'a> {
    fn new(discs: &'a [Disc], grid: &Grid) -> Self {
        let (nbx, nby) = (32.min(grid.nx).max(1), 32.min(grid.ny).max(1));
        let bw = grid.hx * grid.nx as f64 / nbx as f64;
        let bh = grid.hy * grid.ny as f64 / nby as f64;
        let mut index = Self {
            discs,
            x0: grid.x0,
            y0: grid.y0,
            bw,
            bh,
            nbx,
            nby,
            buckets: vec![Vec::new(); nbx * nby],
        };
        for (k, d) in discs.iter().enumerate() {
            let (c0, c1, r0, r1) = index.range(d.x - d.r, d.x + d.r, d.y - d.r, d.y + d.r);
            for r in r0..=r1 {
                for c in c0..=c1 {
                    index.buckets[r * nbx + c].push(k as u32);
                }
            }
        }
        index
    }

    fn range(&self, x_lo: f64, x_hi: f64, y_lo: f64, y_hi: f64) -> (usize, usize, usize, usize) {
        let col = |x: f64| (((x - self.x0) / self.bw).floor().max(0.0) as usize).min(self.nbx - 1);
        let row = |y: f64| (((y - self.y0) / self.bh).floor().max(0.0) as usize).min(self.nby - 1);
        (col(x_lo), col(x_hi), row(y_lo), row(y_hi))
    }

    fn clear(&self, a: Xy, b: Xy) -> bool {
        let (c0, c1, r0, r1) = self.range(a.0.min(b.0), a.0.max(b.0), a.1.min(b.1), a.1.max(b.1));
        for r in r0..=r1 {
            for c in c0..=c1 {
                for &k in &self.buckets[r * self.nbx + c] {
                    let d = &self.discs[k as usize];
                    if !clear(std::slice::from_ref(d), a, b) {
                        return false;
                    }
                }
            }
        }
        true
    }
}

/// Basic Theta* from `start` to `goal` avoiding `discs`; `None` when no corridor exists.
/// Positions of the end cells are the true start/goal when those are free, else the nearest free
/// cell centre (the polyline then begins/ends with the true point).
fn theta_star(grid: &Grid, discs: &[Disc], start: Xy, goal: Xy) -> Option<Vec<Xy>> {
    let cells = grid.nx * grid.ny;
    let index = DiscIndex::new(discs, grid);
    let free: Vec<bool> = (0..cells)
        .map(|i| {
            let p = grid.centre(i);
            index.clear(p, p)
        })
        .collect();
    let nearest_free = |p: Xy| -> Option<usize> {
        let c = grid.cell_of(p);
        if free[c] && clear(discs, p, grid.centre(c)) {
            return Some(c);
        }
        (0..cells)
            .filter(|&i| free[i])
            .min_by(|&a, &b| dist(p, grid.centre(a)).total_cmp(&dist(p, grid.centre(b))))
    };
    let s = nearest_free(start)?;
    let g = nearest_free(goal)?;
    if !connected(grid, &free, s, g) {
        return None;
    }
    let start_free = !inside_any(discs, start) && clear(discs, start, grid.centre(s));
    let goal_free = !inside_any(discs, goal) && clear(discs, goal, grid.centre(g));
    let pos = |i: usize| -> Xy {
        if i == s && start_free {
            start
        } else if i == g && goal_free {
            goal
        } else {
            grid.centre(i)
        }
    };
    let mut gcost = vec![f64::INFINITY; cells];
    let mut parent = vec![usize::MAX; cells];
    let mut closed = vec![false; cells];
    let goal_pos = pos(g);
    let mut open = BinaryHeap::new();
    gcost[s] = 0.0;
    parent[s] = s;
    // Non-negative f64 order as their bit patterns; ties by cell index (deterministic).
    open.push(Reverse((dist(pos(s), goal_pos).to_bits(), s)));
    while let Some(Reverse((_, u))) = open.pop() {
        if closed[u] {
            continue;
        }
        if u == g {
            let mut path = vec![pos(g)];
            let mut v = g;
            while parent[v] != v {
                v = parent[v];
                path.push(pos(v));
            }
            path.reverse();
            if !start_free {
                path.insert(0, start);
            }
            if !goal_free {
                path.push(goal);
            }
            return Some(path);
        }
        closed[u] = true;
        let (uc, ur) = ((u % grid.nx) as isize, (u / grid.nx) as isize);
        for (dc, dr) in [
            (-1, -1),
            (0, -1),
            (1, -1),
            (-1, 0),
            (1, 0),
            (-1, 1),
            (0, 1),
            (1, 1),
        ] {
            let (c, r) = (uc + dc, ur + dr);
            if c < 0 || r < 0 || c >= grid.nx as isize || r >= grid.ny as isize {
                continue;
            }
            let v = r as usize * grid.nx + c as usize;
            if closed[v] || !free[v] {
                continue;
            }
            let pv = pos(v);
            let p = parent[u];
            let (via, cost) = if index.clear(pos(p), pv) {
                (p, gcost[p] + dist(pos(p), pv))
            } else if index.clear(pos(u), pv) {
                (u, gcost[u] + dist(pos(u), pv))
            } else {
                continue;
            };
            if cost < gcost[v] {
                gcost[v] = cost;
                parent[v] = via;
                open.push(Reverse(((cost + dist(pv, goal_pos)).to_bits(), v)));
            }
        }
    }
    None
}

/// Whether cell `g` is reachable from `s` through 8-connected free cells: a flood fill, cheap
/// next to Theta*'s line-of-sight tests. Theta* only steps between 8-neighbouring free cells, so
/// when this is false it would fail too, after expanding every free cell it can reach (what made
/// the failed search for an alternative through a closed corridor cost 40–56 ms on
/// `valley-corridor`); when true, the search runs as before.
fn connected(grid: &Grid, free: &[bool], s: usize, g: usize) -> bool {
    let mut seen = vec![false; free.len()];
    let mut stack = vec![s];
    seen[s] = true;
    while let Some(u) = stack.pop() {
        if u == g {
            return true;
        }
        let (uc, ur) = ((u % grid.nx) as isize, (u / grid.nx) as isize);
        for dr in -1..=1 {
            for dc in -1..=1 {
                let (c, r) = (uc + dc, ur + dr);
                if c < 0 || r < 0 || c >= grid.nx as isize || r >= grid.ny as isize {
                    continue;
                }
                let v = r as usize * grid.nx + c as usize;
                if free[v] && !seen[v] {
                    seen[v] = true;
                    stack.push(v);
                }
            }
        }
    }
    false
}

/// `n` points evenly spaced by arc length strictly between the ends of `poly`.
fn resample(poly: &[Xy], n: usize) -> Vec<Xy> {
    let lens: Vec<f64> = poly.windows(2).map(|w| dist(w[0], w[1])).collect();
    let total: f64 = lens.iter().sum();
    (1..=n)
        .map(|i| {
            let mut s = total * i as f64 / (n + 1) as f64;
            let mut k = 0;
            while k + 1 < lens.len() && s > lens[k] {
                s -= lens[k];
                k += 1;
            }
            let f = if lens[k] > 0.0 {
                (s / lens[k]).min(1.0)
            } else {
                0.0
            };
            let (a, b) = (poly[k], poly[k + 1]);
            (a.0 + (b.0 - a.0) * f, a.1 + (b.1 - a.1) * f)
        })
        .collect()
}

/// Free nodes at mid-band height over `poly`, raised where a segment would pass closer than the
/// minimum clearance (+ 2 m) to the ground (firepath and paper models; metres frame).
fn nodes_over(problem: &PathProblem, poly: &[Xy]) -> Vec<PlanPoint> {
    let cfg = problem.config();
    let band = cfg.band;
    let n = cfg.n_nodes;
    let mid = 0.5 * (band.h_min_m + band.h_max_m);
    let mut pts: Vec<PlanPoint> = std::iter::once(cfg.start)
        .chain(
            resample(poly, n)
                .into_iter()
                .map(|(x, y)| PlanPoint::new(x, y, mid)),
        )
        .chain(std::iter::once(cfg.goal))
        .collect();
    if cfg.cost_model != CostModel::SpsoParity {
        let dem = problem.dem();
        let step = 0.5 * dem.cell_width_m().min(dem.cell_height_m());
        let need = cfg.uav.min_clearance_m + 2.0;
        let ground = |x: f64, y: f64| ground_m(dem, x, y, f64::MAX / 4.0);
        for _pass in 0..32 {
            let mut raised = false;
            for k in 0..pts.len() - 1 {
                let (a, b) = (pts[k], pts[k + 1]);
                let (za, zb) = (a.agl_m + ground(a.x, a.y), b.agl_m + ground(b.x, b.y));
                let len = dist((a.x, a.y), (b.x, b.y));
                let m = ((len / step).ceil() as usize).clamp(1, 4096);
                let (mut deficit, mut at) = (0.0f64, 0.5);
                for i in 0..=m {
                    let t = i as f64 / m as f64;
                    let (x, y) = (a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t);
                    let d = need + ground(x, y) - (za + (zb - za) * t);
                    if d > deficit {
                        deficit = d;
                        at = t;
                    }
                }
                if deficit <= 1e-6 {
                    continue;
                }
                let a_free = k > 0;
                let b_free = k + 1 < pts.len() - 1;
                let lift = |p: &mut PlanPoint, by: f64| {
                    let new = (p.agl_m + by).min(band.h_max_m);
                    if new > p.agl_m {
                        p.agl_m = new;
                        true
                    } else {
                        false
                    }
                };
                raised |= match (a_free, b_free) {
                    (true, true) => {
                        let ra = lift(&mut pts[k], deficit);
                        lift(&mut pts[k + 1], deficit) | ra
                    }
                    (true, false) => lift(&mut pts[k], deficit / (1.0 - at).max(0.05)),
                    (false, true) => lift(&mut pts[k + 1], deficit / at.max(0.05)),
                    (false, false) => false,
                };
            }
            if !raised {
                break;
            }
        }
    }
    pts[1..=n].to_vec()
}

/// The decision vector of `nodes`, inside the problem's bounds: the exact inverse encoding when
/// it fits the box, else a node-by-node rebuild that aims each clamped step from the decoded
/// previous node at the target node.
fn encode_inside(problem: &PathProblem, nodes: &[PlanPoint]) -> Option<Vec<f64>> {
    let bounds = problem.bounds();
    if let Ok(x) = problem.encode(nodes) {
        if bounds.contains(&x) {
            return Some(x);
        }
    }
    let enc = problem.encoding();
    let (lo, hi) = (bounds.lower(), bounds.upper());
    let mut x = Vec::with_capacity(3 * nodes.len());
    let mut prev = enc.start();
    for (j, target) in nodes.iter().enumerate() {
        let (dx, dy, dz) = (
            target.x - prev.x,
            target.y - prev.y,
            target.agl_m - prev.agl_m,
        );
        let rho = (dx * dx + dy * dy + dz * dz).sqrt();
        let psi = if rho > 0.0 { (dz / rho).asin() } else { 0.0 };
        let mut phi = dx.atan2(dy);
        let centre = 0.5 * (lo[3 * j + 2] + hi[3 * j + 2]);
        while phi - centre > std::f64::consts::PI {
            phi -= 2.0 * std::f64::consts::PI;
        }
        while centre - phi > std::f64::consts::PI {
            phi += 2.0 * std::f64::consts::PI;
        }
        let v = [rho, psi, phi];
        for (d, value) in v.iter().enumerate() {
            x.push(value.clamp(lo[3 * j + d], hi[3 * j + d]));
        }
        let decoded = enc.decode(&padded(&x, nodes.len()));
        prev = decoded[j];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

/// `x` extended with zero steps to `n` nodes (decoding the prefix only needs the prefix).
fn padded(x: &[f64], n: usize) -> Vec<f64> {
    let mut v = x.to_vec();
    v.resize(3 * n, 0.0);
    v
}

/// Graph-search polylines (problem frame), best first, up to `k`; `Err` says why none exists.
pub fn graph_paths(problem: &PathProblem, k: usize) -> Result<Vec<Vec<Xy>>, String> {
    let cfg = problem.config();
    let c = problem.encoding().clamp_box();
    let dem = problem.dem();
    let (w, h) = (c.x_max - c.x_min, c.y_max - c.y_min);
    let (cell_w, cell_h) = if cfg.cost_model == CostModel::SpsoParity {
        (1.0, 1.0)
    } else {
        (dem.cell_width_m(), dem.cell_height_m())
    };
    // Cell size: never finer than the DEM nor than 512 cells a side, and no finer than a third
    // of the smallest threat radius needs (at least 48 cells a side): the corridors between
    // threats are what the grid must resolve, and a coarse grid keeps seeding cheap.
    let r_min = cfg
        .threats
        .iter()
        .map(|t| t.radius_m + cfg.uav.diameter_m)
        .fold(f64::INFINITY, f64::min);
    let coarse = (r_min / 3.0).min(w.max(h) / 48.0);
    let cell = cell_w
        .max(cell_h)
        .max(if coarse.is_finite() { coarse } else { 0.0 });
    let nx = ((w / cell).ceil() as usize).clamp(2, MAX_GRID_CELLS);
    let ny = ((h / cell).ceil() as usize).clamp(2, MAX_GRID_CELLS);
    let grid = Grid {
        nx,
        ny,
        x0: c.x_min,
        y0: c.y_min,
        hx: w / nx as f64,
        hy: h / ny as f64,
    };
    let margin = 0.5 * (grid.hx * grid.hx + grid.hy * grid.hy).sqrt();
    let (start, goal) = ((cfg.start.x, cfg.start.y), (cfg.goal.x, cfg.goal.y));
    let d = cfg.uav.diameter_m;
    let s = cfg.uav.safety_distance_m;
    let mut last_err = String::new();
    let r_mean = if cfg.threats.is_empty() {
        0.0
    } else {
        cfg.threats.iter().map(|t| t.radius_m).sum::<f64>() / cfg.threats.len() as f64
    };
    // Room for rounding the corners (see `fillet`): a quarter of the mean radius beyond R + D + S.
    let room = 0.25 * r_mean;
    for extra in [d + s + room, d + s, d] {
        let discs: Vec<Disc> = cfg
            .threats
            .iter()
            .map(|t| Disc {
                x: t.x,
                y: t.y,
                r: t.radius_m + extra + margin,
            })
            .collect();
        let Some(best) = theta_star(&grid, &discs, start, goal) else {
            last_err = format!(
                "no corridor on a {nx} × {ny} grid with threats inflated by {extra:.1} + {margin:.1}"
            );
            continue;
        };
        let mut paths = vec![best];
        // Alternatives: block each earlier path's corridor away from the ends.
        let width = (3.0 * margin).max(dist(start, goal) / 20.0);
        let mut blocked = discs.clone();
        while paths.len() < k {
            let prev = paths.last().expect("one path");
            for p in resample(prev, ((polyline_len(prev) / width).ceil() as usize).max(1)) {
                if dist(p, start) > 3.0 * width && dist(p, goal) > 3.0 * width {
                    blocked.push(Disc {
                        x: p.0,
                        y: p.1,
                        r: width,
                    });
                }
            }
            match theta_star(&grid, &blocked, start, goal) {
                Some(alt) => paths.push(alt),
                None => break,
            }
        }
        // Round the corners within the slack beyond R + D + S, so the resampled nodes turn by
        // less than the turn limit (the corners of an any-angle path are sharp).
        let slack = (extra - d - s).max(0.0) + margin;
        return Ok(paths.into_iter().map(|p| fillet(&p, slack)).collect());
    }
    Err(last_err)
}

/// `poly` with every interior corner replaced by a circular arc tangent to both segments that
/// leaves the corner by at most `max_deviation` (the arc's middle is `r (1/cos(θ/2) − 1)` from the
/// corner for a turn θ) and uses at most half of each adjacent segment; arcs sampled every ≤ 5°.
fn fillet(poly: &[Xy], max_deviation: f64) -> Vec<Xy> {
    if poly.len() < 3 || max_deviation <= 0.0 {
        return poly.to_vec();
    }
    let mut out = vec![poly[0]];
    for i in 1..poly.len() - 1 {
        let (a, p, b) = (poly[i - 1], poly[i], poly[i + 1]);
        let (l_in, l_out) = (dist(a, p), dist(p, b));
        if l_in == 0.0 || l_out == 0.0 {
            out.push(p);
            continue;
        }
        let u = ((p.0 - a.0) / l_in, (p.1 - a.1) / l_in);
        let v = ((b.0 - p.0) / l_out, (b.1 - p.1) / l_out);
        let cross = u.0 * v.1 - u.1 * v.0;
        let theta = cross.atan2(u.0 * v.0 + u.1 * v.1);
        let turn = theta.abs();
        if !(1e-3..=3.0).contains(&turn) {
            out.push(p);
            continue;
        }
        let half = 0.5 * turn;
        let mut r = max_deviation / (1.0 / half.cos() - 1.0);
        let mut t = r * half.tan();
        let t_max = 0.5 * l_in.min(l_out);
        if t > t_max {
            t = t_max;
            r = t / half.tan();
        }
        let start = (p.0 - t * u.0, p.1 - t * u.1);
        // Centre on the inside of the turn.
        let side = theta.signum();
        let n = (-u.1 * side, u.0 * side);
        let c = (start.0 + r * n.0, start.1 + r * n.1);
        let a0 = (start.1 - c.1).atan2(start.0 - c.0);
        let k = ((turn / 5f64.to_radians()).ceil() as usize).max(2);
        for j in 0..=k {
            let ang = a0 + side * turn * j as f64 / k as f64;
            out.push((c.0 + r * ang.cos(), c.1 + r * ang.sin()));
        }
    }
    out.push(poly[poly.len() - 1]);
    out
}

fn polyline_len(p: &[Xy]) -> f64 {
    p.windows(2).map(|w| dist(w[0], w[1])).sum()
}

/// The seeds of `problem` for `mode`, best first, and what was done.
pub fn seeds_for(problem: &PathProblem, mode: SeedingMode) -> (Vec<Vec<f64>>, SeedReport) {
    let start = Instant::now();
    let cfg = problem.config();
    let mut report = SeedReport {
        mode,
        ..SeedReport::default()
    };
    let mut seeds = Vec::new();
    let line = [(cfg.start.x, cfg.start.y), (cfg.goal.x, cfg.goal.y)];
    match mode {
        SeedingMode::None => {}
        SeedingMode::Line => {
            if let Some(x) = encode_inside(problem, &nodes_over(problem, &line)) {
                report.built += 1;
                seeds.push(x);
            }
        }
        SeedingMode::Graph => {
            match graph_paths(problem, MAX_GRAPH_PATHS) {
                Ok(paths) => {
                    report.graph_paths = paths.len();
                    let mut scored = Vec::new();
                    for p in &paths {
                        if let Some(x) = encode_inside(problem, &nodes_over(problem, p)) {
                            report.built += 1;
                            let e = problem.evaluate_detailed(&x);
                            if e.breakdown.get("threat").is_none_or(|g| g.amount == 0.0) {
                                scored.push((e.violation, e.objectives[0], x));
                            }
                        }
                    }
                    // Best first: least violation, then shortest (stable: search order on ties).
                    scored.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
                    seeds.extend(scored.into_iter().map(|(_, _, x)| x));
                    if seeds.is_empty() {
                        report.warning = Some(format!(
                            "{}: none of {} graph paths stays free of threats inside the \
                             encoding's bounds; the search starts unseeded",
                            cfg.name,
                            paths.len()
                        ));
                    }
                }
                Err(why) => {
                    report.warning = Some(format!(
                        "{}: graph search found no path ({why}); the search starts unseeded",
                        cfg.name
                    ))
                }
            }
            // The straight line joins when some graph seed exists (it spans the short end of
            // the front).
            if !seeds.is_empty() {
                if let Some(x) = encode_inside(problem, &nodes_over(problem, &line)) {
                    report.built += 1;
                    seeds.push(x);
                }
            }
        }
    }
    report.kept = seeds.len();
    report.elapsed = start.elapsed();
    (seeds, report)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resample_is_even_by_arc_length() {
        let pts = resample(&[(0.0, 0.0), (3.0, 0.0), (3.0, 3.0)], 5);
        assert_eq!(pts.len(), 5);
        assert!((pts[0].0 - 1.0).abs() < 1e-12 && pts[0].1 == 0.0);
        assert!((pts[4].0 - 3.0).abs() < 1e-12 && (pts[4].1 - 2.0).abs() < 1e-12);
    }

    #[test]
    fn theta_star_goes_around_a_wall_and_reports_a_barrier() {
        let grid = Grid {
            nx: 50,
            ny: 50,
            x0: 0.0,
            y0: 0.0,
            hx: 20.0,
            hy: 20.0,
        };
        let wall: Vec<Disc> = (0..8)
            .map(|i| Disc {
                x: 100.0 + 60.0 * i as f64,
                y: 500.0,
                r: 40.0,
            })
            .collect();
        let path = theta_star(&grid, &wall, (300.0, 100.0), (300.0, 900.0)).unwrap();
        assert!(path.windows(2).all(|w| clear(&wall, w[0], w[1])));
        assert_eq!(path[0], (300.0, 100.0));
        assert_eq!(*path.last().unwrap(), (300.0, 900.0));
        // Any-angle: a handful of corners, not a staircase.
        assert!(path.len() <= 6, "{path:?}");
        let full: Vec<Disc> = (0..20)
            .map(|i| Disc {
                x: 60.0 * i as f64,
                y: 500.0,
                r: 40.0,
            })
            .collect();
        assert!(theta_star(&grid, &full, (300.0, 100.0), (300.0, 900.0)).is_none());
        let free: Vec<bool> = (0..grid.nx * grid.ny)
            .map(|i| !inside_any(&full, grid.centre(i)))
            .collect();
        let (s, g) = (grid.cell_of((300.0, 100.0)), grid.cell_of((300.0, 900.0)));
        assert!(!connected(&grid, &free, s, g));
        let free: Vec<bool> = (0..grid.nx * grid.ny)
            .map(|i| !inside_any(&wall, grid.centre(i)))
            .collect();
        assert!(connected(&grid, &free, s, g));
    }
}
