//! KML 2.2 (OGC 07-147r2) for Google Earth: every drone's path as a
//! `LineString` with `altitudeMode` absolute (AMSL), waypoints as points,
//! and each no-fly zone as a polygon at its drawn top altitude with
//! `extrude` on, which Google Earth renders as a solid cylinder down to the
//! ground. Coordinates are `lon,lat,alt`. Each path's `<description>` says
//! how its mission ends ([`crate::MissionEnd`]).

use std::fmt::Write;

use crate::error::MissionError;
use crate::geo::circle_ring;
use crate::FlightPlan;

/// Points used to draw a circle.
pub const CIRCLE_SEGMENTS: usize = 72;

/// KML colours (aabbggrr) cycled over the drones.
const PATH_COLOURS: [&str; 6] = [
    "ff0055ff", "ffff7700", "ff00aa00", "ffaa00aa", "ff00cccc", "ff777777",
];

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn coord(out: &mut String, lon: f64, lat: f64, alt: f64) {
    let _ = write!(out, "{lon:.8},{lat:.8},{alt:.3} ");
}

/// Writes one KML document for a whole fleet. The no-fly zones are taken
/// from the first plan (a mission's threats are shared by all drones).
pub fn to_kml(document_name: &str, plans: &[FlightPlan]) -> Result<String, MissionError> {
    for p in plans {
        p.validate()?;
    }
    let mut out = String::new();
    out.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    out.push_str("<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n");
    let _ = writeln!(out, "<name>{}</name>", escape(document_name));
    for (i, colour) in PATH_COLOURS.iter().enumerate() {
        let _ = writeln!(
            out,
            "<Style id=\"path{i}\"><LineStyle><color>{colour}</color><width>3</width></LineStyle></Style>"
        );
    }
    out.push_str("<Style id=\"threat\"><LineStyle><color>ff0000cc</color><width>1</width></LineStyle><PolyStyle><color>660000ff</color></PolyStyle></Style>\n");
    out.push_str("<Style id=\"waypoint\"><IconStyle><scale>0.6</scale></IconStyle></Style>\n");
    out.push_str("<Folder>\n<name>Paths</name>\n");
    for (i, plan) in plans.iter().enumerate() {
        let _ = writeln!(
            out,
            "<Placemark>\n<name>{}</name>\n<description>mission end: {} ({})</description>\n<styleUrl>#path{}</styleUrl>\n<LineString>\n<altitudeMode>absolute</altitudeMode>",
            escape(&plan.name),
            plan.end.name(),
            escape(plan.end.describe()),
            i % PATH_COLOURS.len()
        );
        out.push_str("<coordinates>");
        for w in &plan.path {
            coord(
                &mut out,
                w.position.lon_deg,
                w.position.lat_deg,
                w.altitude_amsl_m,
            );
        }
        out.pop();
        out.push_str("</coordinates>\n</LineString>\n</Placemark>\n");
        for (k, w) in plan.path.iter().enumerate() {
            let label = match k {
                0 => "start".to_string(),
                k if k + 1 == plan.path.len() => "goal".to_string(),
                k => format!("node {k}"),
            };
            let _ = writeln!(
                out,
                "<Placemark><name>{} {}</name><styleUrl>#waypoint</styleUrl><Point><altitudeMode>absolute</altitudeMode><coordinates>{:.8},{:.8},{:.3}</coordinates></Point></Placemark>",
                escape(&plan.name),
                label,
                w.position.lon_deg,
                w.position.lat_deg,
                w.altitude_amsl_m
            );
        }
    }
    out.push_str("</Folder>\n<Folder>\n<name>No-fly zones</name>\n");
    if let Some(first) = plans.first() {
        for c in &first.no_fly {
            let _ = writeln!(
                out,
                "<Placemark>\n<name>{} (r = {} m)</name>\n<styleUrl>#threat</styleUrl>\n<Polygon>\n<extrude>1</extrude>\n<altitudeMode>absolute</altitudeMode>\n<outerBoundaryIs><LinearRing><coordinates>",
                escape(&c.name),
                c.radius_m
            );
            let ring = circle_ring(c.center, c.radius_m, CIRCLE_SEGMENTS);
            for p in &ring {
                coord(&mut out, p.lon_deg, p.lat_deg, c.top_amsl_m);
            }
            out.pop();
            out.push_str(
                "</coordinates></LinearRing></outerBoundaryIs>\n</Polygon>\n</Placemark>\n",
            );
        }
    }
    out.push_str("</Folder>\n</Document>\n</kml>\n");
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn contains_absolute_path_and_extruded_threat() {
        let mut plan = crate::fixture::plan();
        plan.name = "uav <1> & co".into();
        let kml = to_kml("demo", &[plan]).unwrap();
        assert!(kml.contains("<name>uav &lt;1&gt; &amp; co</name>"));
        assert!(kml.contains("<description>mission end: rtl (return to launch)</description>"));
        assert!(kml.contains("<coordinates>105.62000000,-10.50000000,360.250 105.62500000,-10.49500000,371.500 105.63000000,-10.49000000,355.000</coordinates>"));
        assert_eq!(kml.matches("<extrude>1</extrude>").count(), 1);
        assert_eq!(
            kml.matches("<altitudeMode>absolute</altitudeMode>").count(),
            5
        );
    }
}
