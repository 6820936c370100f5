//! The area's metres as WGS84 latitude and longitude.
//!
//! The projection is the local tangent plane at a reference point (the `[geo]` origin,
//! the centre of the area), to first order: x [m] is east, y [m] is north,
//!
//! ```text
//! lat = lat0 + y / M(lat0)            M: the meridional radius of curvature
//! lon = lon0 + x / (N(lat0)·cos lat0)  N: the prime-vertical radius of curvature
//! ```
//!
//! with WGS84's semi-major axis and flattening. Within 1 km of the origin the error is
//! under 0.2 m at latitudes below 60°, far below a CAM's resolution of its confidence
//! and close to its 1e-7° (1.1 cm) quantum; the inverse is exact for the forward map.

/// WGS84 semi-major axis [m].
const WGS84_A_M: f64 = 6_378_137.0;
/// WGS84 flattening.
const WGS84_F: f64 = 1.0 / 298.257_223_563;

/// The reference point of the projection and its radii.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GeoOrigin {
    /// Latitude of the area's centre [deg], in (−90, 90).
    pub lat_deg: f64,
    /// Longitude of the area's centre [deg], in [−180, 180].
    pub lon_deg: f64,
    /// Meridional radius of curvature at the origin [m].
    m_m: f64,
    /// Prime-vertical radius times cos(lat0) at the origin [m].
    n_cos_m: f64,
}

impl GeoOrigin {
    /// The projection about (`lat_deg`, `lon_deg`) [deg].
    #[must_use]
    pub fn new(lat_deg: f64, lon_deg: f64) -> GeoOrigin {
        let e2 = WGS84_F * (2.0 - WGS84_F);
        let phi = lat_deg.to_radians();
        let w = (1.0 - e2 * phi.sin().powi(2)).sqrt();
        let n = WGS84_A_M / w;
        let m = WGS84_A_M * (1.0 - e2) / (w * w * w);
        GeoOrigin { lat_deg, lon_deg, m_m: m, n_cos_m: n * phi.cos() }
    }

    /// (latitude, longitude) [deg] of the area point (`x_m` east, `y_m` north) [m].
    #[must_use]
    pub fn to_wgs84(&self, x_m: f64, y_m: f64) -> (f64, f64) {
        let lon = self.lon_deg + (x_m / self.n_cos_m).to_degrees();
        // Across the antimeridian the longitude wraps into [−180, 180).
        ((self.lat_deg + (y_m / self.m_m).to_degrees()).clamp(-90.0, 90.0), (lon + 180.0).rem_euclid(360.0) - 180.0)
    }

    /// The area point (x east, y north) [m] of (`lat_deg`, `lon_deg`) [deg].
    #[must_use]
    pub fn to_area(&self, lat_deg: f64, lon_deg: f64) -> (f64, f64) {
        let dlon = (lon_deg - self.lon_deg + 180.0).rem_euclid(360.0) - 180.0;
        (dlon.to_radians() * self.n_cos_m, (lat_deg - self.lat_deg).to_radians() * self.m_m)
    }
}

/// An angle counter-clockwise from +x (east) [rad] as a heading clockwise from north
/// [deg], in [0, 360).
#[must_use]
pub fn heading_from_north_deg(heading_rad: f64) -> f64 {
    (90.0 - heading_rad.to_degrees()).rem_euclid(360.0)
}

/// Degrees in tenths of a microdegree (the 1e-7° unit of ETSI's latitude and longitude).
#[must_use]
pub fn deg_e7(deg: f64) -> i32 {
    (deg * 1e7).round() as i32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_metre_north_is_a_meridian_metre_and_the_inverse_returns_the_point() {
        let g = GeoOrigin::new(43.6163, 7.0663);
        let (lat, lon) = g.to_wgs84(0.0, 1000.0);
        // One degree of latitude is about 111.1 km at 43.6°.
        assert!((lat - 43.6163 - 1000.0 / 111_116.0).abs() < 2e-6, "{lat}");
        assert!((lon - 7.0663).abs() < 1e-12, "{lon}");
        let (lat, lon) = g.to_wgs84(-734.5, 250.25);
        let (x, y) = g.to_area(lat, lon);
        assert!((x + 734.5).abs() < 1e-6 && (y - 250.25).abs() < 1e-6, "{x} {y}");
    }

    #[test]
    fn headings_turn_from_east_counter_clockwise_to_north_clockwise() {
        assert!((heading_from_north_deg(0.0) - 90.0).abs() < 1e-9);
        assert!(heading_from_north_deg(std::f64::consts::FRAC_PI_2).abs() < 1e-9);
        assert!((heading_from_north_deg(std::f64::consts::PI) - 270.0).abs() < 1e-9);
        assert!((heading_from_north_deg(-std::f64::consts::FRAC_PI_2) - 180.0).abs() < 1e-9);
        assert_eq!(deg_e7(43.616_300_04), 436_163_000);
    }
}
