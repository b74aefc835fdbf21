//! Transverse Mercator on the GRS80 ellipsoid, forward and inverse, with Krüger's series to
//! order n⁶ as given by Karney, "Transverse Mercator with an accuracy of a few nanometers",
//! J. Geodesy 85:475–485 (2011), eqs. (7)–(11), (35)–(36). Used for UTM/MGA rasters
//! (`uav-model.md` §1: georeferenced DEMs keep their CRS so exports can give WGS84 lat/lon).
//!
//! GRS80 (GDA94, NAD83, ETRS89) and WGS84 differ only in 1/f at the 10⁻¹⁰ level (< 0.1 mm);
//! GRS80 is used for all of them. Accuracy of the series is well below 1 mm within a UTM zone.

use crate::frames::LatLon;

/// GRS80 semi-major axis (m).
pub const A_M: f64 = 6_378_137.0;
/// GRS80 flattening.
pub const F: f64 = 1.0 / 298.257_222_101;
/// UTM central scale factor.
pub const K0: f64 = 0.9996;
/// UTM false easting (m).
pub const FALSE_EASTING_M: f64 = 500_000.0;
/// UTM false northing in the southern hemisphere (m).
pub const FALSE_NORTHING_SOUTH_M: f64 = 10_000_000.0;

/// A UTM zone (1–60) and hemisphere.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct UtmZone {
    /// Zone number 1..=60.
    pub zone: u8,
    /// Southern hemisphere (false northing 10 000 km).
    pub south: bool,
}

impl UtmZone {
    /// Central meridian in degrees.
    pub fn central_meridian_deg(&self) -> f64 {
        f64::from(self.zone) * 6.0 - 183.0
    }
}

/// Series coefficients, computed once per call (cheap: a handful of multiplications).
struct Series {
    e: f64,
    a_rect: f64,
    alpha: [f64; 6],
    beta: [f64; 6],
}

fn series() -> Series {
    let n = F / (2.0 - F);
    let n2 = n * n;
    let n3 = n2 * n;
    let n4 = n3 * n;
    let n5 = n4 * n;
    let n6 = n5 * n;
    let e = (F * (2.0 - F)).sqrt();
    let a_rect = A_M / (1.0 + n) * (1.0 + n2 / 4.0 + n4 / 64.0 + n6 / 256.0);
    let alpha = [
        n / 2.0 - 2.0 / 3.0 * n2 + 5.0 / 16.0 * n3 + 41.0 / 180.0 * n4 - 127.0 / 288.0 * n5
            + 7891.0 / 37800.0 * n6,
        13.0 / 48.0 * n2 - 3.0 / 5.0 * n3 + 557.0 / 1440.0 * n4 + 281.0 / 630.0 * n5
            - 1_983_433.0 / 1_935_360.0 * n6,
        61.0 / 240.0 * n3 - 103.0 / 140.0 * n4
            + 15061.0 / 26880.0 * n5
            + 167_603.0 / 181_440.0 * n6,
        49561.0 / 161_280.0 * n4 - 179.0 / 168.0 * n5 + 6_601_661.0 / 7_257_600.0 * n6,
        34729.0 / 80640.0 * n5 - 3_418_889.0 / 1_995_840.0 * n6,
        212_378_941.0 / 319_334_400.0 * n6,
    ];
    let beta = [
        n / 2.0 - 2.0 / 3.0 * n2 + 37.0 / 96.0 * n3 - 1.0 / 360.0 * n4 - 81.0 / 512.0 * n5
            + 96199.0 / 604_800.0 * n6,
        1.0 / 48.0 * n2 + 1.0 / 15.0 * n3 - 437.0 / 1440.0 * n4 + 46.0 / 105.0 * n5
            - 1_118_711.0 / 3_870_720.0 * n6,
        17.0 / 480.0 * n3 - 37.0 / 840.0 * n4 - 209.0 / 4480.0 * n5 + 5569.0 / 90720.0 * n6,
        4397.0 / 161_280.0 * n4 - 11.0 / 504.0 * n5 - 830_251.0 / 7_257_600.0 * n6,
        4583.0 / 161_280.0 * n5 - 108_847.0 / 3_991_680.0 * n6,
        20_648_693.0 / 638_668_800.0 * n6,
    ];
    Series {
        e,
        a_rect,
        alpha,
        beta,
    }
}

/// τ′ (tangent of the conformal latitude) from τ = tan φ (Karney eq. 7).
fn tau_prime(tau: f64, e: f64) -> f64 {
    let s1 = (1.0 + tau * tau).sqrt();
    let sigma = (e * (e * tau / s1).atanh()).sinh();
    tau * (1.0 + sigma * sigma).sqrt() - sigma * s1
}

/// Forward TM: geographic position to (x, y) metres relative to the central meridian and the
/// equator, before scale factor and false origin.
fn forward_raw(lat_rad: f64, dlon_rad: f64) -> (f64, f64) {
    let s = series();
    let tau = lat_rad.tan();
    let taup = tau_prime(tau, s.e);
    let xi_p = taup.atan2(dlon_rad.cos());
    let eta_p = (dlon_rad.sin() / (taup * taup + dlon_rad.cos().powi(2)).sqrt()).asinh();
    let mut xi = xi_p;
    let mut eta = eta_p;
    for (j, a) in s.alpha.iter().enumerate() {
        let k = 2.0 * (j + 1) as f64;
        xi += a * (k * xi_p).sin() * (k * eta_p).cosh();
        eta += a * (k * xi_p).cos() * (k * eta_p).sinh();
    }
    (s.a_rect * eta, s.a_rect * xi)
}

/// Inverse of [`forward_raw`].
fn inverse_raw(x_m: f64, y_m: f64) -> (f64, f64) {
    let s = series();
    let xi = y_m / s.a_rect;
    let eta = x_m / s.a_rect;
    let mut xi_p = xi;
    let mut eta_p = eta;
    for (j, b) in s.beta.iter().enumerate() {
        let k = 2.0 * (j + 1) as f64;
        xi_p -= b * (k * xi).sin() * (k * eta).cosh();
        eta_p -= b * (k * xi).cos() * (k * eta).sinh();
    }
    let taup = xi_p.sin() / (eta_p.sinh().powi(2) + xi_p.cos().powi(2)).sqrt();
    let dlon = eta_p.sinh().atan2(xi_p.cos());
    // Newton's method for τ from τ′ (Karney eqs. 19–21); converges in 2–3 steps.
    let e2 = s.e * s.e;
    let mut tau = taup;
    for _ in 0..8 {
        let tp = tau_prime(tau, s.e);
        let d = (taup - tp) / (1.0 + tp * tp).sqrt() * (1.0 + (1.0 - e2) * tau * tau)
            / ((1.0 - e2) * (1.0 + tau * tau).sqrt());
        tau += d;
        if d.abs() <= 1e-14 * tau.abs().max(1.0) {
            break;
        }
    }
    (tau.atan(), dlon)
}

/// Transverse Mercator forward with central meridian `lon0_deg` and scale `k0` (no false
/// origin): returns (x east, y north) in metres.
pub fn tm_forward(lon0_deg: f64, k0: f64, p: LatLon) -> (f64, f64) {
    let (x, y) = forward_raw(p.lat_deg.to_radians(), (p.lon_deg - lon0_deg).to_radians());
    (k0 * x, k0 * y)
}

/// Inverse of [`tm_forward`].
pub fn tm_inverse(lon0_deg: f64, k0: f64, x_m: f64, y_m: f64) -> LatLon {
    let (lat, dlon) = inverse_raw(x_m / k0, y_m / k0);
    LatLon::new(lat.to_degrees(), lon0_deg + dlon.to_degrees())
}

/// UTM easting/northing (m) of a geographic position in `zone`.
pub fn utm_forward(zone: UtmZone, p: LatLon) -> (f64, f64) {
    let (x, y) = tm_forward(zone.central_meridian_deg(), K0, p);
    let fn_m = if zone.south {
        FALSE_NORTHING_SOUTH_M
    } else {
        0.0
    };
    (x + FALSE_EASTING_M, y + fn_m)
}

/// Geographic position of a UTM easting/northing in `zone`.
pub fn utm_inverse(zone: UtmZone, easting_m: f64, northing_m: f64) -> LatLon {
    let fn_m = if zone.south {
        FALSE_NORTHING_SOUTH_M
    } else {
        0.0
    };
    tm_inverse(
        zone.central_meridian_deg(),
        K0,
        easting_m - FALSE_EASTING_M,
        northing_m - fn_m,
    )
}

/// Meridional (M) and normal (N) radii of curvature (m) of GRS80 at latitude `lat_rad`.
pub fn radii_of_curvature(lat_rad: f64) -> (f64, f64) {
    let e2 = F * (2.0 - F);
    let w2 = 1.0 - e2 * lat_rad.sin().powi(2);
    (A_M * (1.0 - e2) / (w2 * w2.sqrt()), A_M / w2.sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Meridian arc length from the equator by composite Simpson integration of M(φ): an
    /// independent derivation of TM northings on the central meridian.
    fn meridian_arc_m(lat_deg: f64) -> f64 {
        let n = 20_000;
        let b = lat_deg.to_radians();
        let h = b / n as f64;
        let mut s = radii_of_curvature(0.0).0 + radii_of_curvature(b).0;
        for i in 1..n {
            let w = if i % 2 == 1 { 4.0 } else { 2.0 };
            s += w * radii_of_curvature(i as f64 * h).0;
        }
        s * h / 3.0
    }

    #[test]
    fn central_meridian_at_equator() {
        let z = UtmZone {
            zone: 48,
            south: true,
        };
        let (e, n) = utm_forward(z, LatLon::new(0.0, 105.0));
        assert!(
            (e - 500_000.0).abs() < 1e-6 && (n - 10_000_000.0).abs() < 1e-6,
            "{e} {n}"
        );
        let zn = UtmZone {
            zone: 31,
            south: false,
        };
        let (e, n) = utm_forward(zn, LatLon::new(0.0, 3.0));
        assert!((e - 500_000.0).abs() < 1e-6 && n.abs() < 1e-6);
        let p = utm_inverse(z, 500_000.0, 10_000_000.0);
        assert!(p.lat_deg.abs() < 1e-12 && (p.lon_deg - 105.0).abs() < 1e-12);
    }

    #[test]
    fn central_meridian_northing_is_scaled_meridian_arc() {
        for lat in [-80.0, -45.0, -10.5, 1.0, 30.0, 60.0, 84.0] {
            let (x, y) = tm_forward(0.0, K0, LatLon::new(lat, 0.0));
            let want = K0 * meridian_arc_m(f64::abs(lat)) * f64::signum(lat);
            assert!(x.abs() < 1e-9);
            assert!((y - want).abs() < 1e-4, "lat {lat}: {y} vs {want}");
        }
        // The quarter meridian of GRS80 is 10 001 965.7293 m.
        let (_, y) = tm_forward(0.0, 1.0, LatLon::new(90.0, 0.0));
        assert!((y - 10_001_965.729_3).abs() < 1e-3, "{y}");
    }

    #[test]
    fn scale_factor_on_the_equator_matches_mercator() {
        // At the origin the point scale is exactly k0 and the equator's radius is a.
        let d = 1e-6_f64;
        let (x1, _) = tm_forward(0.0, K0, LatLon::new(0.0, 0.0));
        let (x2, _) = tm_forward(0.0, K0, LatLon::new(0.0, d));
        let scale = (x2 - x1) / (A_M * d.to_radians());
        assert!((scale - K0).abs() < 1e-9, "{scale}");
    }

    #[test]
    fn round_trip_many_points_below_a_millimetre() {
        let z = UtmZone {
            zone: 48,
            south: true,
        };
        let mut worst = 0.0f64;
        for i in 0..=40 {
            for j in 0..=24 {
                let lat = -80.0 + 160.0 * i as f64 / 40.0;
                let lon = z.central_meridian_deg() - 4.0 + 8.0 * j as f64 / 24.0;
                let p = LatLon::new(lat, lon);
                let (e, n) = utm_forward(z, p);
                let q = utm_inverse(z, e, n);
                let (e2, n2) = utm_forward(z, q);
                worst = worst.max((e - e2).hypot(n - n2));
                let (m, nn) = radii_of_curvature(lat.to_radians());
                let dn = (q.lat_deg - lat).to_radians() * m;
                let de = (q.lon_deg - lon).to_radians() * nn * lat.to_radians().cos();
                assert!(dn.hypot(de) < 1e-3, "{p:?} -> {q:?}");
            }
        }
        assert!(worst < 1e-3, "worst {worst} m");
    }

    #[test]
    fn published_utm_example_off_the_central_meridian() {
        // Eiffel Tower, 48.8582°N 2.2945°E → 31U 448252 5411933 (C. Veness, "Movable Type
        // Scripts: UTM / WGS-84", worked example; rounded to the metre there).
        let z = UtmZone {
            zone: 31,
            south: false,
        };
        let (e, n) = utm_forward(z, LatLon::new(48.8582, 2.2945));
        assert!(
            (e - 448_252.0).abs() < 0.5 && (n - 5_411_933.0).abs() < 0.5,
            "{e} {n}"
        );
        let back = utm_inverse(z, e, n);
        assert!((back.lat_deg - 48.8582).abs() < 1e-10 && (back.lon_deg - 2.2945).abs() < 1e-10);
    }

    #[test]
    fn symmetric_about_central_meridian_and_equator() {
        let (x1, y1) = tm_forward(0.0, K0, LatLon::new(-20.0, 2.5));
        let (x2, y2) = tm_forward(0.0, K0, LatLon::new(20.0, -2.5));
        assert!((x1 + x2).abs() < 1e-6 && (y1 + y2).abs() < 1e-6);
    }
}
