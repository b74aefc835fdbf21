//! Can the goal be reached at all? A planar check run when a scenario is loaded (issue #6:
//! "a goal unreachable within the map" must be a clear error, not an optimizer run that ends
//! with an infeasible path).
//!
//! Threats are infinitely tall no-fly cylinders (spec `uav-model.md` §3, F2) and every path
//! node is clamped into the map's pixel-centre extent (§2), so a path is a planar curve inside
//! that rectangle. If the threat disks cut the rectangle so that start and goal lie in
//! different pieces, every path collides, whatever the optimizer does.
//!
//! The test is conservative: it may miss a barrier but never reports one that is not there.
//! The extent is divided into at most 1024 × 1024 cells; a cell is *blocked* only when it lies
//! entirely inside one threat disk (its four corners strictly inside: disks are convex), and a
//! flood fill over the 4-connected unblocked cells starts at the start's cell. A continuous
//! curve that avoids every disk never enters a blocked cell, and where it passes between two
//! diagonal cells through their shared corner, one of the two other cells at that corner is
//! unblocked (otherwise the corner would lie inside a disk), so the flood fill follows it too.
//! Cells covered only by the union of several disks stay unblocked, which is what makes the
//! check conservative. The disk radius is the threat's `R` alone (without the vehicle's
//! diameter), which keeps it valid for both cost models.
//!
//! Most maps need no grid at all: disks that neither overlap one another nor reach the map's
//! edge cannot separate anything (the rectangle minus disjoint interior disks is connected), so
//! [`ThreatMap::new`] checks that first (a sweep over the disks sorted by x). The blocked grid,
//! when needed, is built once per scenario and flooded once per UAV.

use std::collections::VecDeque;

use terrain::LocalPoint;

/// Cells per side at most.
const MAX_SIDE: usize = 1024;
/// The fill is skipped when the threats' bounding boxes hold more cells than this in total
/// (thousands of huge overlapping threats), so loading never becomes slow.
const MAX_WORK_CELLS: usize = 64 << 20;

/// A threat disk in the model frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Disk {
    /// Centre (m).
    pub centre: LocalPoint,
    /// Radius (m).
    pub radius_m: f64,
}

/// The answer of [`separating_threats`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Reachability {
    /// No barrier was found (the goal may still be hard to reach).
    NoBarrierFound,
    /// Start and goal are separated; the indices (into the disk slice, ascending) of the
    /// threats bordering the side (start's or goal's) that borders fewer of them.
    Separated(Vec<usize>),
    /// The check was skipped: too much work for the threats given.
    NotChecked,
}

/// Whether the disks separate `start` from `goal` inside the rectangle `[min, max]`: one
/// [`ThreatMap`] query.
///
/// ```
/// use terrain::LocalPoint;
/// use uav::reachability::{separating_threats, Disk, Reachability};
/// let (min, max) = (LocalPoint::new(0.0, 0.0), LocalPoint::new(1000.0, 1000.0));
/// // A wall of overlapping disks across the map at y = 500.
/// let wall: Vec<Disk> = (0..=10)
///     .map(|k| Disk { centre: LocalPoint::new(100.0 * k as f64, 500.0), radius_m: 90.0 })
///     .collect();
/// let (s, g) = (LocalPoint::new(500.0, 100.0), LocalPoint::new(500.0, 900.0));
/// assert!(matches!(separating_threats(min, max, s, g, &wall), Reachability::Separated(_)));
/// // Without the last disk there is a gap at the east edge.
/// assert_eq!(separating_threats(min, max, s, g, &wall[..10]), Reachability::NoBarrierFound);
/// ```
pub fn separating_threats(
    min: LocalPoint,
    max: LocalPoint,
    start: LocalPoint,
    goal: LocalPoint,
    disks: &[Disk],
) -> Reachability {
    ThreatMap::new(min, max, disks).separating(start, goal)
}

/// The threat disks of one map, prepared for many start/goal queries.
#[derive(Debug, Clone)]
pub struct ThreatMap {
    kind: MapKind,
}

#[derive(Debug, Clone)]
enum MapKind {
    /// Provably no barrier anywhere.
    Open,
    /// Too much work to build the grid.
    Unchecked,
    /// The blocked-cell grid.
    Grid(Grid),
}

#[derive(Debug, Clone)]
struct Grid {
    min: LocalPoint,
    nx: usize,
    ny: usize,
    cw: f64,
    ch: f64,
    /// `1 + index` of a disk containing the whole cell, 0 if none.
    blocked_by: Vec<u32>,
}

impl Grid {
    fn cell_of(&self, p: LocalPoint) -> usize {
        let col = (((p.x_m - self.min.x_m) / self.cw).floor().max(0.0) as usize).min(self.nx - 1);
        let row = (((p.y_m - self.min.y_m) / self.ch).floor().max(0.0) as usize).min(self.ny - 1);
        row * self.nx + col
    }
}

/// True when some disk overlaps another or reaches the rectangle's edge: only then can the
/// disks separate two points of the rectangle.
fn may_separate(min: LocalPoint, max: LocalPoint, disks: &[Disk]) -> bool {
    let touches_edge = |d: &Disk| {
        d.centre.x_m - d.radius_m <= min.x_m
            || d.centre.x_m + d.radius_m >= max.x_m
            || d.centre.y_m - d.radius_m <= min.y_m
            || d.centre.y_m + d.radius_m >= max.y_m
    };
    if disks.iter().any(touches_edge) {
        return true;
    }
    let mut by_x: Vec<&Disk> = disks.iter().collect();
    by_x.sort_by(|a, b| a.centre.x_m.total_cmp(&b.centre.x_m));
    let r_max = disks.iter().map(|d| d.radius_m).fold(0.0, f64::max);
    for (i, a) in by_x.iter().enumerate() {
        for b in &by_x[i + 1..] {
            if b.centre.x_m - a.centre.x_m > a.radius_m + r_max {
                break;
            }
            let (dx, dy) = (b.centre.x_m - a.centre.x_m, b.centre.y_m - a.centre.y_m);
            let r = a.radius_m + b.radius_m;
            if dx * dx + dy * dy <= r * r {
                return true;
            }
        }
    }
    false
}

impl ThreatMap {
    /// Prepares the disks inside the rectangle `[min, max]`.
    pub fn new(min: LocalPoint, max: LocalPoint, disks: &[Disk]) -> Self {
        let (w, h) = (max.x_m - min.x_m, max.y_m - min.y_m);
        let degenerate = !(w > 0.0 && h > 0.0 && w.is_finite() && h.is_finite());
        if disks.is_empty() || degenerate || !may_separate(min, max, disks) {
            return Self {
                kind: MapKind::Open,
            };
        }
        let cell = w.max(h) / MAX_SIDE as f64;
        let nx = ((w / cell).ceil() as usize).clamp(1, MAX_SIDE);
        let ny = ((h / cell).ceil() as usize).clamp(1, MAX_SIDE);
        let mut grid = Grid {
            min,
            nx,
            ny,
            cw: w / nx as f64,
            ch: h / ny as f64,
            blocked_by: Vec::new(),
        };
        let col_of = |x: f64| (((x - min.x_m) / grid.cw).floor().max(0.0) as usize).min(nx - 1);
        let row_of = |y: f64| (((y - min.y_m) / grid.ch).floor().max(0.0) as usize).min(ny - 1);
        let boxes: Vec<(usize, usize, usize, usize)> = disks
            .iter()
            .map(|d| {
                let r = d.radius_m.max(0.0);
                (
                    col_of(d.centre.x_m - r),
                    col_of(d.centre.x_m + r),
                    row_of(d.centre.y_m - r),
                    row_of(d.centre.y_m + r),
                )
            })
            .collect();
        let work: usize = boxes
            .iter()
            .map(|&(c0, c1, r0, r1)| (c1 - c0 + 1).saturating_mul(r1 - r0 + 1))
            .fold(0usize, usize::saturating_add);
        if work > MAX_WORK_CELLS {
            return Self {
                kind: MapKind::Unchecked,
            };
        }
        let (cw, ch) = (grid.cw, grid.ch);
        let mut blocked_by = vec![0u32; nx * ny];
        for (k, (d, &(c0, c1, r0, r1))) in disks.iter().zip(&boxes).enumerate() {
            let r2 = d.radius_m * d.radius_m;
            let inside = |x: f64, y: f64| {
                let (dx, dy) = (x - d.centre.x_m, y - d.centre.y_m);
                dx * dx + dy * dy < r2
            };
            for row in r0..=r1 {
                let (y0, y1) = (min.y_m + row as f64 * ch, min.y_m + (row + 1) as f64 * ch);
                for col in c0..=c1 {
                    let (x0, x1) = (min.x_m + col as f64 * cw, min.x_m + (col + 1) as f64 * cw);
                    let cell_index = row * nx + col;
                    if blocked_by[cell_index] == 0
                        && inside(x0, y0)
                        && inside(x1, y0)
                        && inside(x0, y1)
                        && inside(x1, y1)
                    {
                        blocked_by[cell_index] = k as u32 + 1;
                    }
                }
            }
        }
        grid.blocked_by = blocked_by;
        Self {
            kind: MapKind::Grid(grid),
        }
    }

    /// Whether the disks separate `start` from `goal`.
    pub fn separating(&self, start: LocalPoint, goal: LocalPoint) -> Reachability {
        let g = match &self.kind {
            MapKind::Open => return Reachability::NoBarrierFound,
            MapKind::Unchecked => return Reachability::NotChecked,
            MapKind::Grid(g) => g,
        };
        let (start_cell, goal_cell) = (g.cell_of(start), g.cell_of(goal));
        if g.blocked_by[start_cell] != 0 || g.blocked_by[goal_cell] != 0 {
            // Only possible for a point on a disk's boundary; the loader refuses points inside.
            return Reachability::NoBarrierFound;
        }
        let Some(from_start) = region_border(&g.blocked_by, g.nx, g.ny, start_cell, goal_cell)
        else {
            return Reachability::NoBarrierFound;
        };
        // Name the threats around the smaller side: the ring around a walled-in goal, not
        // every threat the start's side touches.
        let from_goal =
            region_border(&g.blocked_by, g.nx, g.ny, goal_cell, start_cell).unwrap_or_default();
        let mut around = if !from_goal.is_empty() && from_goal.len() < from_start.len() {
            from_goal
        } else {
            from_start
        };
        around.sort_unstable();
        around.dedup();
        Reachability::Separated(around)
    }
}

/// Flood fill over unblocked 4-neighbours from `from`: `None` when it reaches `to`, else the
/// disks (0-based) of the blocked cells bordering the region, with repeats.
fn region_border(
    blocked_by: &[u32],
    nx: usize,
    ny: usize,
    from: usize,
    to: usize,
) -> Option<Vec<usize>> {
    let mut seen = vec![false; nx * ny];
    let mut queue = VecDeque::from([from]);
    seen[from] = true;
    let mut bordering = Vec::new();
    while let Some(c) = queue.pop_front() {
        if c == to {
            return None;
        }
        let (row, col) = (c / nx, c % nx);
        let neighbours = [
            (col > 0).then(|| c - 1),
            (col + 1 < nx).then(|| c + 1),
            (row > 0).then(|| c - nx),
            (row + 1 < ny).then(|| c + nx),
        ];
        for n in neighbours.into_iter().flatten() {
            if seen[n] {
                continue;
            }
            if blocked_by[n] != 0 {
                bordering.push(blocked_by[n] as usize - 1);
                continue;
            }
            seen[n] = true;
            queue.push_back(n);
        }
    }
    Some(bordering)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> LocalPoint {
        LocalPoint::new(x, y)
    }

    fn disk(x: f64, y: f64, r: f64) -> Disk {
        Disk {
            centre: p(x, y),
            radius_m: r,
        }
    }

    const MIN: LocalPoint = LocalPoint { x_m: 0.0, y_m: 0.0 };
    const MAX: LocalPoint = LocalPoint {
        x_m: 1000.0,
        y_m: 1000.0,
    };

    #[test]
    fn a_ring_of_threats_around_the_goal_separates_it() {
        // Eight disks of radius 120 on a circle of radius 250 around (500, 500): neighbours
        // 191 m apart overlap by 49 m.
        let ring: Vec<Disk> = (0..8)
            .map(|k| {
                let a = k as f64 * std::f64::consts::TAU / 8.0;
                disk(500.0 + 250.0 * a.cos(), 500.0 + 250.0 * a.sin(), 120.0)
            })
            .collect();
        let r = separating_threats(MIN, MAX, p(50.0, 50.0), p(500.0, 500.0), &ring);
        assert_eq!(r, Reachability::Separated((0..8).collect()));
        // Inside-out: the goal outside, the start inside.
        let r = separating_threats(MIN, MAX, p(500.0, 500.0), p(50.0, 50.0), &ring);
        assert!(matches!(r, Reachability::Separated(_)));
        // One disk removed opens the ring.
        let r = separating_threats(MIN, MAX, p(50.0, 50.0), p(500.0, 500.0), &ring[1..]);
        assert_eq!(r, Reachability::NoBarrierFound);
    }

    #[test]
    fn disks_that_only_touch_leave_the_gap_open() {
        // Two disks whose edges are 1 m apart across a strip of the map: still passable.
        let pair = [disk(250.0, 500.0, 250.0), disk(750.5, 500.0, 249.5)];
        let r = separating_threats(MIN, MAX, p(500.0, 50.0), p(500.0, 950.0), &pair);
        assert_eq!(r, Reachability::NoBarrierFound);
    }

    #[test]
    fn a_wall_against_the_map_edges_separates_only_with_both_ends_closed() {
        let wall: Vec<Disk> = (0..=10)
            .map(|k| disk(100.0 * k as f64, 500.0, 80.0))
            .collect();
        let (s, g) = (p(500.0, 100.0), p(500.0, 900.0));
        assert!(matches!(
            separating_threats(MIN, MAX, s, g, &wall),
            Reachability::Separated(_)
        ));
        // Start and goal on the same side: no barrier between them.
        assert_eq!(
            separating_threats(MIN, MAX, s, p(900.0, 100.0), &wall),
            Reachability::NoBarrierFound
        );
        assert_eq!(
            separating_threats(MIN, MAX, s, g, &wall[1..]),
            Reachability::NoBarrierFound
        );
    }

    #[test]
    fn no_threats_and_degenerate_maps_find_nothing() {
        assert_eq!(
            separating_threats(MIN, MAX, p(1.0, 1.0), p(9.0, 9.0), &[]),
            Reachability::NoBarrierFound
        );
        assert_eq!(
            separating_threats(MIN, MIN, MIN, MIN, &[disk(0.0, 0.0, 1.0)]),
            Reachability::NoBarrierFound
        );
    }

    #[test]
    fn disjoint_interior_disks_need_no_grid_and_one_map_serves_every_uav() {
        let apart = [disk(300.0, 300.0, 100.0), disk(700.0, 700.0, 100.0)];
        assert!(!may_separate(MIN, MAX, &apart));
        let map = ThreatMap::new(MIN, MAX, &apart);
        assert!(matches!(map.kind, MapKind::Open));
        assert_eq!(
            map.separating(p(1.0, 1.0), p(999.0, 999.0)),
            Reachability::NoBarrierFound
        );
        // Overlapping, or touching the edge, needs the grid.
        assert!(may_separate(
            MIN,
            MAX,
            &[disk(300.0, 300.0, 100.0), disk(450.0, 300.0, 60.0)]
        ));
        assert!(may_separate(MIN, MAX, &[disk(50.0, 500.0, 60.0)]));
        // A corner cut off by one disk touching two edges.
        let corner = [disk(100.0, 100.0, 130.0)];
        let map = ThreatMap::new(MIN, MAX, &corner);
        assert_eq!(
            map.separating(p(2.0, 2.0), p(900.0, 900.0)),
            Reachability::Separated(vec![0])
        );
        assert_eq!(
            map.separating(p(300.0, 300.0), p(900.0, 900.0)),
            Reachability::NoBarrierFound
        );
    }

    #[test]
    fn very_many_huge_threats_are_not_checked() {
        let many = vec![disk(500.0, 500.0, 2000.0); 100];
        assert_eq!(
            separating_threats(MIN, MAX, p(1.0, 1.0), p(9.0, 9.0), &many),
            Reachability::NotChecked
        );
    }
}
