//! WGS84 positions and the small amount of geodesy the exporters need
//! (circles drawn as polygons).

use crate::error::MissionError;

/// Mean Earth radius (IUGG), metres; circles of a few hundred metres drawn
/// on the sphere differ from the ellipsoid by well under a metre.
pub const EARTH_RADIUS_M: f64 = 6_371_008.8;

/// A WGS84 latitude/longitude in decimal degrees.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GeoPoint {
    /// Latitude, degrees north (−90..90).
    pub lat_deg: f64,
    /// Longitude, degrees east (−180..180).
    pub lon_deg: f64,
}

impl GeoPoint {
    /// A point from latitude and longitude in degrees.
    pub fn new(lat_deg: f64, lon_deg: f64) -> Self {
        Self { lat_deg, lon_deg }
    }

    /// Rejects NaN and out-of-range coordinates.
    pub fn validate(&self, field: &str) -> Result<(), MissionError> {
        let lat_ok = self.lat_deg.is_finite() && (-90.0..=90.0).contains(&self.lat_deg);
        let lon_ok = self.lon_deg.is_finite() && (-180.0..=180.0).contains(&self.lon_deg);
        if !(lat_ok && lon_ok) {
            return Err(MissionError::InvalidValue {
                field: field.to_string(),
                value: format!("({}, {})", self.lat_deg, self.lon_deg),
                expected: "latitude in [-90, 90] and longitude in [-180, 180] degrees".into(),
            });
        }
        Ok(())
    }

    /// The point reached by going `distance_m` along the great circle with
    /// initial bearing `bearing_rad` (clockwise from north).
    pub fn destination(&self, bearing_rad: f64, distance_m: f64) -> GeoPoint {
        let d = distance_m / EARTH_RADIUS_M;
        let lat1 = self.lat_deg.to_radians();
        let lon1 = self.lon_deg.to_radians();
        let lat2 = (lat1.sin() * d.cos() + lat1.cos() * d.sin() * bearing_rad.cos()).asin();
        let lon2 = lon1
            + (bearing_rad.sin() * d.sin() * lat1.cos()).atan2(d.cos() - lat1.sin() * lat2.sin());
        let lon = (lon2.to_degrees() + 540.0).rem_euclid(360.0) - 180.0;
        GeoPoint::new(lat2.to_degrees(), lon)
    }

    /// Great-circle (haversine) distance, metres.
    pub fn distance_m(&self, other: &GeoPoint) -> f64 {
        let (la1, la2) = (self.lat_deg.to_radians(), other.lat_deg.to_radians());
        let dla = la2 - la1;
        let dlo = (other.lon_deg - self.lon_deg).to_radians();
        let h = (dla / 2.0).sin().powi(2) + la1.cos() * la2.cos() * (dlo / 2.0).sin().powi(2);
        2.0 * EARTH_RADIUS_M * h.sqrt().asin()
    }
}

/// `n` points of a circle, counter-clockwise seen from above (east of north
/// first... bearings decreasing), closed: the first point is repeated at the
/// end, as KML and GeoJSON rings require.
pub fn circle_ring(center: GeoPoint, radius_m: f64, n: usize) -> Vec<GeoPoint> {
    let n = n.max(3);
    let mut ring: Vec<GeoPoint> = (0..n)
        .map(|k| {
            // Decreasing bearing = counter-clockwise (RFC 7946 §3.1.6
            // right-hand rule for exterior rings).
            let bearing = -(k as f64) * std::f64::consts::TAU / n as f64;
            center.destination(bearing, radius_m)
        })
        .collect();
    ring.push(ring[0]);
    ring
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circle_points_are_at_the_radius_and_closed() {
        let c = GeoPoint::new(-10.49, 105.63);
        let ring = circle_ring(c, 250.0, 32);
        assert_eq!(ring.len(), 33);
        assert_eq!(ring[0], ring[32]);
        for p in &ring {
            assert!((c.distance_m(p) - 250.0).abs() < 1e-6);
        }
        // counter-clockwise: positive signed area in (lon, lat)
        let area: f64 = ring
            .windows(2)
            .map(|w| w[0].lon_deg * w[1].lat_deg - w[1].lon_deg * w[0].lat_deg)
            .sum();
        assert!(area > 0.0);
    }

    #[test]
    fn validation() {
        assert!(GeoPoint::new(91.0, 0.0).validate("p").is_err());
        assert!(GeoPoint::new(0.0, f64::NAN).validate("p").is_err());
        assert!(GeoPoint::new(-10.0, 105.0).validate("p").is_ok());
    }
}
