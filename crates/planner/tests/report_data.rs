//! The report's embedded data for a real plan (issue 17): threats carry their safety margin
//! `D + S`, the side view gets the hard clearance, every Pareto-set member has its detail
//! (length, clearance, separation, constraint verdicts), and the chosen member's WGS84
//! waypoints — from which the page generates its `.plan` download — are exactly those of the
//! `.plan` file the planner writes.

use std::path::Path;

use planner::{Figures, NoObserver, PlanRequest};

fn report_data(html: &str) -> viz::ReportData {
    let open = "<script id=\"firepath-data\" type=\"application/json\">";
    let start = html.find(open).expect("data element") + open.len();
    let end = start
        + html[start..]
            .find("</script>")
            .expect("end of the data element");
    serde_json::from_str(&html[start..end].replace("<\\/", "</")).expect("report data parses")
}

#[test]
fn report_data_holds_margins_member_details_and_the_flown_missions() {
    let mut r = PlanRequest::new("default");
    r.population = Some(10);
    r.evaluations = Some(40);
    r.seed = Some(3);
    // A short run may end infeasible: write the .plan files anyway, to compare with.
    r.allow_infeasible = true;
    let outcome = r.resolve().unwrap().run(&mut NoObserver).unwrap();
    let files = outcome.artefacts(Figures::Svg).unwrap();
    let file = |p: &str| {
        files
            .iter()
            .find(|a| a.path == Path::new(p))
            .unwrap_or_else(|| panic!("no {p}"))
    };
    let data = report_data(std::str::from_utf8(&file("report.html").bytes).unwrap());
    let sc = &outcome.scenario;
    let margin = sc.vehicle.diameter_m + sc.vehicle.safety_distance_m;
    assert_eq!(data.threats.len(), sc.threats.len());
    for t in &data.threats {
        assert!((t.margin_m - margin).abs() < 1e-12, "{t:?}");
    }
    for p in &data.paths {
        assert_eq!(p.band_agl.clearance_m, sc.vehicle.min_clearance_m);
    }
    assert_eq!(data.default_pairs.len(), outcome.uavs.len());
    assert_eq!(data.geofence_wgs84.len(), sc.threats.len());
    let mut plans_checked = 0;
    for (k, (ps, u)) in data.path_sets.iter().zip(&outcome.uavs).enumerate() {
        assert_eq!(ps.members.len(), u.members.len());
        assert_eq!(ps.speed_mps, sc.uavs[k].airspeed_mps);
        for (m, e) in ps.members.iter().zip(&u.members) {
            assert!(
                (m.min_clearance_m - e.min_clearance_m).abs()
                    <= 1e-9 * e.min_clearance_m.abs().max(1.0)
            );
            assert!(m.length_m > 0.0);
            assert_eq!(m.constraints.len(), e.breakdown.groups.len());
            for (c, g) in m.constraints.iter().zip(&e.breakdown.groups) {
                assert_eq!(c.name, g.name);
                assert!((c.amount - g.amount).abs() <= 1e-12 * g.amount.abs().max(1.0));
                assert!(g.amount <= 0.0 || c.binding, "a violated group binds");
            }
            // Later drones have a closest approach; the first has none.
            assert_eq!(m.min_separation_m.is_some(), k > 0);
            assert_eq!(m.waypoints_wgs84.len(), e.flown.len());
            assert!(m.home_wgs84.is_some());
        }
        // The page's mission data of the chosen member is the written .plan's.
        let plan_path = format!("{0}/{0}.plan", u.id);
        if let Some(plan) = files.iter().find(|a| a.path == Path::new(&plan_path)) {
            plans_checked += 1;
            let plan: serde_json::Value = serde_json::from_slice(&plan.bytes).unwrap();
            let items = plan["mission"]["items"].as_array().unwrap();
            let waypoints: Vec<&serde_json::Value> = items
                .iter()
                .filter(|it| matches!(it["command"].as_u64(), Some(16 | 22)))
                .collect();
            let chosen = &ps.members[ps.chosen];
            assert_eq!(waypoints.len(), chosen.waypoints_wgs84.len());
            for (it, w) in waypoints.iter().zip(&chosen.waypoints_wgs84) {
                let p = it["params"].as_array().unwrap();
                for i in 0..3 {
                    let got = p[4 + i].as_f64().unwrap();
                    assert!(
                        (got - w[i]).abs() <= 1e-9 * w[i].abs().max(1.0),
                        "{it} vs {w:?}"
                    );
                }
            }
            // the page's final item is the written plan's (return to launch by default)
            let end = chosen
                .mission_end
                .expect("the default mission ends with RTL");
            let last = items.last().unwrap();
            assert_eq!(last["command"].as_u64(), Some(u64::from(end.command)));
            assert_eq!(last["frame"].as_u64(), Some(u64::from(end.plan_frame)));
            assert_eq!(end.command, 20);
            let home = plan["mission"]["plannedHomePosition"].as_array().unwrap();
            let h = chosen.home_wgs84.unwrap();
            for i in 0..3 {
                let got = home[i].as_f64().unwrap();
                assert!(
                    (got - h[i]).abs() <= 1e-9 * h[i].abs().max(1.0),
                    "{home:?} vs {h:?}"
                );
            }
        }
    }
    assert_eq!(plans_checked, outcome.uavs.len());
}
