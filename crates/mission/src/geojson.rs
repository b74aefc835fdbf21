//! GeoJSON (RFC 7946): a `FeatureCollection` with one `LineString` per
//! drone path and one `Polygon` per no-fly zone. Positions are
//! `[longitude, latitude, altitude]` in WGS84 (RFC 7946 §3.1.1; the altitude
//! is metres above mean sea level here, which the `altitude_reference`
//! property states); exterior rings are closed and counter-clockwise
//! (§3.1.6). Each path's `mission_end` property names how its mission ends
//! ([`crate::MissionEnd::name`]). A mission without real geography must not be written as
//! GeoJSON: callers only pass WGS84 plans.

use crate::error::MissionError;
use crate::geo::circle_ring;
use crate::json::Json;
use crate::kml::CIRCLE_SEGMENTS;
use crate::FlightPlan;

fn position(lon: f64, lat: f64, alt: f64) -> Json {
    Json::Arr(vec![Json::num(lon), Json::num(lat), Json::num(alt)])
}

/// Writes a fleet as one GeoJSON `FeatureCollection`. The no-fly zones are
/// taken from the first plan.
pub fn to_geojson(plans: &[FlightPlan]) -> Result<String, MissionError> {
    for p in plans {
        p.validate()?;
    }
    let mut features = Vec::new();
    for plan in plans {
        let coords = plan
            .path
            .iter()
            .map(|w| position(w.position.lon_deg, w.position.lat_deg, w.altitude_amsl_m))
            .collect();
        features.push(Json::obj([
            ("type", Json::str("Feature")),
            (
                "geometry",
                Json::obj([
                    ("type", Json::str("LineString")),
                    ("coordinates", Json::Arr(coords)),
                ]),
            ),
            (
                "properties",
                Json::obj([
                    ("name", Json::str(&plan.name)),
                    ("kind", Json::str("path")),
                    ("speed_mps", Json::num(plan.speed_mps)),
                    ("altitude_reference", Json::str("AMSL")),
                    ("mission_end", Json::str(plan.end.name())),
                ]),
            ),
        ]));
    }
    if let Some(first) = plans.first() {
        for c in &first.no_fly {
            let ring = circle_ring(c.center, c.radius_m, CIRCLE_SEGMENTS)
                .into_iter()
                .map(|p| Json::Arr(vec![Json::num(p.lon_deg), Json::num(p.lat_deg)]))
                .collect();
            features.push(Json::obj([
                ("type", Json::str("Feature")),
                (
                    "geometry",
                    Json::obj([
                        ("type", Json::str("Polygon")),
                        ("coordinates", Json::Arr(vec![Json::Arr(ring)])),
                    ]),
                ),
                (
                    "properties",
                    Json::obj([
                        ("name", Json::str(&c.name)),
                        ("kind", Json::str("no-fly")),
                        ("radius_m", Json::num(c.radius_m)),
                        (
                            "center",
                            Json::Arr(vec![
                                Json::num(c.center.lon_deg),
                                Json::num(c.center.lat_deg),
                            ]),
                        ),
                    ]),
                ),
            ]));
        }
    }
    let doc = Json::obj([
        ("type", Json::str("FeatureCollection")),
        ("features", Json::Arr(features)),
    ]);
    Ok(doc.to_pretty())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn is_valid_json_with_lon_lat_order() {
        let text = to_geojson(&[crate::fixture::plan()]).unwrap();
        let v: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert_eq!(v["type"], "FeatureCollection");
        let line = &v["features"][0]["geometry"];
        assert_eq!(line["type"], "LineString");
        assert_eq!(line["coordinates"][0][0], 105.62);
        assert_eq!(line["coordinates"][0][1], -10.5);
        assert_eq!(v["features"][0]["properties"]["mission_end"], "rtl");
        let ring = v["features"][1]["geometry"]["coordinates"][0]
            .as_array()
            .unwrap();
        assert_eq!(ring.first(), ring.last());
        assert_eq!(ring.len(), CIRCLE_SEGMENTS + 1);
    }
}
