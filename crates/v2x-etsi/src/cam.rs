//! The Cooperative Awareness Message, EN 302 637-2 v1.4.1 (CAM PDU v2, CDD TS 102 894-2
//! v1.3.1), in UPER with its GeoNetworking single-hop broadcast and BTP-B headers.

use c_its_parser::standards::cam_1_4_1::cam_pdu_descriptions as cam;
use c_its_parser::standards::cdd_1_3_1_1::its_container as cdd;

use crate::geo::{deg_e7, GeoOrigin};
use crate::gn::{self, Position, Routing, PORT_CAM};
use crate::EncodeError;

/// ETSI station type of a passenger car.
pub const STATION_PASSENGER_CAR: u8 = 5;
/// ETSI station type of a roadside unit.
pub const STATION_RSU: u8 = 15;
/// Most path points a path history holds (CDD: `PathHistory` SIZE(0..40)).
pub const MAX_PATH_POINTS: usize = 40;

/// A point of the path history: where the station was, and when.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathPoint {
    /// Area x [m].
    pub x_m: f64,
    /// Area y [m].
    pub y_m: f64,
    /// When [ms of the simulated clock].
    pub t_ms: u64,
}

/// What a vehicle's CAM says, in SI units and area coordinates.
#[derive(Debug, Clone, PartialEq)]
pub struct CamFields {
    /// The node id: the ITS station id and the GeoNetworking address.
    pub station_id: u32,
    /// Whether the station is a roadside unit (an RSU CAM: basic container and an
    /// empty RSU high-frequency container).
    pub rsu: bool,
    /// Generation instant [ms of the simulated clock]: the generation delta time is it
    /// modulo 65 536 (the run starts at the ITS epoch).
    pub t_ms: u64,
    /// Reference position, area x (east) [m].
    pub x_m: f64,
    /// Reference position, area y (north) [m].
    pub y_m: f64,
    /// Speed [m/s].
    pub speed_mps: f64,
    /// Heading clockwise from north [deg].
    pub heading_deg: f64,
    /// Driving backwards.
    pub backward: bool,
    /// Vehicle length [m].
    pub length_m: f64,
    /// Vehicle width [m].
    pub width_m: f64,
    /// Curvature [1/m], positive to the left; None: unavailable.
    pub curvature_per_m: Option<f64>,
    /// Yaw rate [deg/s], positive counter-clockwise; None: unavailable.
    pub yaw_rate_dps: Option<f64>,
    /// The low-frequency container with this path history (newest first), or None.
    pub low_frequency: Option<Vec<PathPoint>>,
}

pub(crate) fn reference_position(geo: &GeoOrigin, x_m: f64, y_m: f64) -> cdd::ReferencePosition {
    let (lat, lon) = geo.to_wgs84(x_m, y_m);
    // The emulator knows the position exactly: 1 cm semi-axes (the finest), no altitude.
    cdd::ReferencePosition::new(
        cdd::Latitude(deg_e7(lat)),
        cdd::Longitude(deg_e7(lon)),
        cdd::PosConfidenceEllipse::new(cdd::SemiAxisLength(1), cdd::SemiAxisLength(1), cdd::HeadingValue(0)),
        cdd::Altitude::new(cdd::AltitudeValue(800_001), cdd::AltitudeConfidence::unavailable),
    )
}

fn high_frequency(f: &CamFields) -> cam::BasicVehicleContainerHighFrequency {
    let heading = ((f.heading_deg * 10.0).round() as u16) % 3600;
    let speed = (f.speed_mps * 100.0).round().clamp(0.0, 16_382.0) as u16;
    let length = (f.length_m * 10.0).round().clamp(1.0, 1022.0) as u16;
    let width = (f.width_m * 10.0).round().clamp(1.0, 61.0) as u8;
    // Curvature in 1/10 000 per metre (±1 022, 1 023 unavailable: CDD v1.3.1); yaw rate
    // in 0.01°/s (±32 766, 32 767 unavailable).
    let (curvature, curvature_confidence) = match f.curvature_per_m {
        Some(c) => {
            ((c * 10_000.0).round().clamp(-1022.0, 1022.0) as i16, cdd::CurvatureConfidence::onePerMeter_0_00002)
        }
        None => (1023, cdd::CurvatureConfidence::unavailable),
    };
    let (yaw, yaw_confidence) = match f.yaw_rate_dps {
        Some(y) => ((y * 100.0).round().clamp(-32_766.0, 32_766.0) as i16, cdd::YawRateConfidence::degSec_000_01),
        None => (32_767, cdd::YawRateConfidence::unavailable),
    };
    cam::BasicVehicleContainerHighFrequency::new(
        cdd::Heading::new(cdd::HeadingValue(heading), cdd::HeadingConfidence(1)),
        cdd::Speed::new(cdd::SpeedValue(speed), cdd::SpeedConfidence(1)),
        if f.backward { cdd::DriveDirection::backward } else { cdd::DriveDirection::forward },
        cdd::VehicleLength::new(
            cdd::VehicleLengthValue(length),
            cdd::VehicleLengthConfidenceIndication::noTrailerPresent,
        ),
        cdd::VehicleWidth(width),
        // Acceleration: not modelled (speeds are piecewise constant): unavailable.
        cdd::LongitudinalAcceleration::new(cdd::LongitudinalAccelerationValue(161), cdd::AccelerationConfidence(102)),
        cdd::Curvature::new(cdd::CurvatureValue(curvature), curvature_confidence),
        if f.yaw_rate_dps.is_some() {
            cdd::CurvatureCalculationMode::yawRateUsed
        } else {
            cdd::CurvatureCalculationMode::unavailable
        },
        cdd::YawRate::new(cdd::YawRateValue(yaw), yaw_confidence),
        None,
        None,
        None,
        None,
        None,
        None,
        None,
    )
}

/// The path history as CDD path points: deltas from the reference position in 1e-7°
/// (±131 071) and delta times in 10 ms (1..65 535). Points out of those ranges end it.
fn path_history(geo: &GeoOrigin, f: &CamFields, points: &[PathPoint]) -> cdd::PathHistory {
    let (lat0, lon0) = geo.to_wgs84(f.x_m, f.y_m);
    let (lat0, lon0) = (deg_e7(lat0), deg_e7(lon0));
    let mut out = Vec::new();
    let mut prev = (lat0, lon0, f.t_ms);
    for p in points.iter().take(MAX_PATH_POINTS) {
        let (lat, lon) = geo.to_wgs84(p.x_m, p.y_m);
        let (lat, lon) = (deg_e7(lat), deg_e7(lon));
        // Each point is a delta from the one before it (the reference position first).
        let (dlat, dlon) = (i64::from(lat) - i64::from(prev.0), i64::from(lon) - i64::from(prev.1));
        let dt = prev.2.saturating_sub(p.t_ms).div_ceil(10).max(1);
        if dlat.abs() > 131_071 || dlon.abs() > 131_071 || dt > 65_535 {
            break;
        }
        out.push(cdd::PathPoint::new(
            cdd::DeltaReferencePosition::new(
                cdd::DeltaLatitude(dlat as i32),
                cdd::DeltaLongitude(dlon as i32),
                cdd::DeltaAltitude(12_800),
            ),
            Some(cdd::PathDeltaTime((dt as i64).into())),
        ));
        prev = (lat, lon, p.t_ms);
    }
    cdd::PathHistory(out)
}

/// The CAM of `f` in UPER (the facilities PDU alone).
///
/// # Errors
/// The encoder refused a value (which the ranges above rule out).
pub fn encode_cam(geo: &GeoOrigin, f: &CamFields) -> Result<Vec<u8>, EncodeError> {
    let header = cdd::ItsPduHeader::new(2, 2, cdd::StationID(f.station_id));
    let station_type = if f.rsu { STATION_RSU } else { STATION_PASSENGER_CAR };
    let basic = cam::BasicContainer::new(cdd::StationType(station_type), reference_position(geo, f.x_m, f.y_m));
    let (hf, lf) = if f.rsu {
        (cam::HighFrequencyContainer::rsuContainerHighFrequency(cam::RSUContainerHighFrequency::new(None)), None)
    } else {
        let lf = f.low_frequency.as_ref().map(|points| {
            cam::LowFrequencyContainer::basicVehicleContainerLowFrequency(cam::BasicVehicleContainerLowFrequency::new(
                cdd::VehicleRole::default,
                // No light is modelled: all off (rasn's bit array, named through the field).
                #[allow(clippy::default_trait_access)]
                cdd::ExteriorLights(Default::default()),
                path_history(geo, f, points),
            ))
        });
        (cam::HighFrequencyContainer::basicVehicleContainerHighFrequency(high_frequency(f)), lf)
    };
    let msg = cam::CAM::new(
        header,
        cam::CoopAwareness::new(
            cam::GenerationDeltaTime((f.t_ms % 65_536) as u16),
            cam::CamParameters::new(basic, hf, lf, None),
        ),
    );
    msg.encode_to_uper().map_err(|e| EncodeError(format!("CAM: {e}")))
}

/// The CAM of `f` with its GeoNetworking single-hop broadcast and BTP-B (port 2001)
/// headers: the bytes after the LLC/SNAP header on air.
///
/// # Errors
/// The encoder refused a value (which the ranges above rule out).
pub fn cam_packet(geo: &GeoOrigin, f: &CamFields) -> Result<Vec<u8>, EncodeError> {
    let body = encode_cam(geo, f)?;
    let (lat_deg, lon_deg) = geo.to_wgs84(f.x_m, f.y_m);
    let source = Position {
        node: f.station_id,
        rsu: f.rsu,
        t_ms: f.t_ms,
        lat_deg,
        lon_deg,
        speed_mps: f.speed_mps,
        heading_deg: f.heading_deg,
    };
    gn::packet(&source, Routing::SingleHop, PORT_CAM, &body)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fields() -> CamFields {
        CamFields {
            station_id: 7,
            rsu: false,
            t_ms: 70_123,
            x_m: 120.5,
            y_m: -60.25,
            speed_mps: 13.89,
            heading_deg: 271.3,
            backward: false,
            length_m: 4.5,
            width_m: 1.8,
            curvature_per_m: Some(0.0),
            yaw_rate_dps: Some(0.0),
            low_frequency: Some(vec![PathPoint { x_m: 118.0, y_m: -60.25, t_ms: 69_900 }]),
        }
    }

    #[test]
    fn a_cam_decodes_to_what_it_was_given() {
        let geo = GeoOrigin::new(43.6163, 7.0663);
        let bytes = cam_packet(&geo, &fields()).unwrap();
        let Ok(c_its_parser::ItsMessage::Cam { transport, etsi, .. }) =
            c_its_parser::de::decode(&bytes, c_its_parser::Headers::GnBtp)
        else {
            panic!("not a CAM: {bytes:02x?}")
        };
        assert!(
            matches!(transport.as_deref(), Some(c_its_parser::transport::TransportHeader::BtpB(b)) if b.destination_port == PORT_CAM)
        );
        assert_eq!(etsi.header.station_id.0, 7);
        assert_eq!(etsi.cam.generation_delta_time.0, (70_123 % 65_536) as u16);
        let p = &etsi.cam.cam_parameters;
        let (lat, lon) = geo.to_wgs84(120.5, -60.25);
        assert_eq!(p.basic_container.reference_position.latitude.0, deg_e7(lat));
        assert_eq!(p.basic_container.reference_position.longitude.0, deg_e7(lon));
        let cam::HighFrequencyContainer::basicVehicleContainerHighFrequency(hf) = &p.high_frequency_container else {
            panic!("a vehicle's container")
        };
        assert_eq!((hf.heading.heading_value.0, hf.speed.speed_value.0), (2713, 1389));
        let Some(cam::LowFrequencyContainer::basicVehicleContainerLowFrequency(lf)) = &p.low_frequency_container else {
            panic!("the low-frequency container")
        };
        assert_eq!(lf.path_history.0.len(), 1);
    }

    #[test]
    fn values_beyond_their_ranges_are_clamped_not_refused() {
        let geo = GeoOrigin::new(-43.0, 179.99);
        for (speed, heading, len, width, curv, yaw) in
            [(0.0, 0.0, 0.1, 0.1, -5.0, -1e6), (500.0, 359.99, 200.0, 9.0, 5.0, 1e6), (1e-9, -0.0, 4.0, 2.0, 0.0, 0.0)]
        {
            let mut f = fields();
            f.speed_mps = speed;
            f.heading_deg = heading;
            f.length_m = len;
            f.width_m = width;
            f.curvature_per_m = Some(curv);
            f.yaw_rate_dps = Some(yaw);
            f.t_ms = u64::MAX / 2;
            f.x_m = 5000.0;
            f.low_frequency =
                Some((0..60).map(|k| PathPoint { x_m: -300.0 * f64::from(k), y_m: 0.0, t_ms: 0 }).collect());
            cam_packet(&geo, &f).unwrap();
            f.rsu = true;
            cam_packet(&geo, &f).unwrap();
        }
    }
}
