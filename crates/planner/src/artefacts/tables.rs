//! The CSV tables of a plan (spec `uav-model.md` §8): `front.csv` (every Pareto-set member's
//! objectives, scalar cost, violation), `paths.csv` (every member's flown path) and
//! `convergence.csv`. Numbers use Rust's shortest round-trip formatting, so equal results give
//! byte-identical files.

use std::fmt::Write as _;

use uav::scenario::Scenario;
use uav::PathEvaluation;

use crate::convergence::Curve;
use crate::georef::nodes_of;

/// Shortest round-trip decimal of `v` (`{}`), `inf`/`nan` spelt as such.
pub(crate) fn shortest(v: f64) -> String {
    format!("{v}")
}

/// `front.csv`: one row per Pareto-set member.
pub fn front_csv(names: &[&str], members: &[PathEvaluation], chosen: usize) -> String {
    let mut s = String::from("member");
    for n in names {
        s += ",";
        s += n;
    }
    s += ",scalar_cost,violation,feasible,chosen\n";
    for (i, e) in members.iter().enumerate() {
        let _ = write!(s, "{i}");
        for f in &e.objectives {
            let _ = write!(s, ",{}", shortest(*f));
        }
        let _ = writeln!(
            s,
            ",{},{},{},{}",
            shortest(e.scalar_cost),
            shortest(e.violation),
            u8::from(e.is_feasible()),
            u8::from(i == chosen)
        );
    }
    s
}

/// `paths.csv`: every member's flown path (start, free nodes, goal; coincident nodes merged,
/// spec §3a), with WGS84 columns when `geographic`.
pub fn paths_csv(scenario: &Scenario, members: &[PathEvaluation], geographic: bool) -> String {
    let mut s = String::from("member,node,x_m,y_m,agl_m,ground_m,z_amsl_m,t_s");
    if geographic {
        s += ",lat_deg,lon_deg";
    }
    s += "\n";
    for (i, e) in members.iter().enumerate() {
        for (k, (p, g)) in e.flown.iter().zip(nodes_of(scenario, e)).enumerate() {
            let _ = write!(
                s,
                "{i},{k},{},{},{},{},{},{}",
                shortest(g.local.x_m),
                shortest(g.local.y_m),
                shortest(p.agl_m),
                shortest(p.ground_m),
                shortest(p.z_abs_m),
                shortest(p.t_s)
            );
            if geographic {
                let (lat, lon) = g
                    .geo
                    .map_or((f64::NAN, f64::NAN), |l| (l.lat_deg, l.lon_deg));
                let _ = write!(s, ",{},{}", shortest(lat), shortest(lon));
            }
            s += "\n";
        }
    }
    s
}

/// `convergence.csv`: `uav,iteration,value,what`.
pub fn convergence_csv<'a>(curves: impl IntoIterator<Item = (&'a str, &'a Curve)>) -> String {
    let mut s = String::from("uav,iteration,value,what\n");
    for (id, c) in curves {
        for (i, v) in c.iterations.iter().zip(&c.values) {
            // `what` holds a comma ("normalised, r = 1.1"): quoted (RFC 4180) so every row
            // has the header's four fields.
            let _ = writeln!(s, "{id},{i},{},\"{}\"", shortest(*v), c.what);
        }
    }
    s
}
