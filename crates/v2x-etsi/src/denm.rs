//! The Decentralized Environmental Notification Message, EN 302 637-3 v1.3.1 (DENM PDU
//! v1, CDD TS 102 894-2 v1.3.1), in UPER with its GeoNetworking GeoBroadcast (circular
//! area) and BTP-B (port 2002) headers.

use c_its_parser::standards::cdd_1_3_1_1::its_container as cdd;
use c_its_parser::standards::denm_1_3_1::denm_pdu_descriptions as denm;

use crate::cam::{reference_position, STATION_PASSENGER_CAR, STATION_RSU};
use crate::geo::GeoOrigin;
use crate::gn::{self, Circle, Position, Routing, PORT_DENM};
use crate::EncodeError;

/// What a DENM says, in SI units and area coordinates.
#[derive(Debug, Clone, PartialEq)]
pub struct DenmFields {
    /// The originating station (its node id).
    pub station_id: u32,
    /// Whether the originator is a roadside unit.
    pub rsu: bool,
    /// The action's sequence number (one per event of the originator).
    pub sequence_number: u16,
    /// When the event was detected [ms of the simulated clock].
    pub detection_ms: u64,
    /// When this DENM was generated (its reference time) [ms of the simulated clock].
    pub reference_ms: u64,
    /// Event position, area x [m].
    pub x_m: f64,
    /// Event position, area y [m].
    pub y_m: f64,
    /// Validity [s] (0..86 400).
    pub validity_s: u32,
    /// Repetition interval [ms] (None: no repetition).
    pub transmission_interval_ms: Option<u16>,
    /// ETSI cause code (TS 102 894-2: 1 traffic condition, 2 accident, 3 roadworks, …).
    pub cause_code: u8,
    /// Sub-cause code.
    pub sub_cause_code: u8,
}

/// The DENM of `f` in UPER (the facilities PDU alone).
///
/// # Errors
/// The encoder refused a value.
pub fn encode_denm(geo: &GeoOrigin, f: &DenmFields) -> Result<Vec<u8>, EncodeError> {
    // ITS timestamps are 42-bit milliseconds.
    let ts = |ms: u64| cdd::TimestampIts(ms % (1 << 42));
    let station_type = if f.rsu { STATION_RSU } else { STATION_PASSENGER_CAR };
    let management = denm::ManagementContainer::new(
        cdd::ActionID {
            originating_station_id: cdd::StationID(f.station_id),
            sequence_number: cdd::SequenceNumber(f.sequence_number),
        },
        ts(f.detection_ms),
        ts(f.reference_ms),
        None,
        reference_position(geo, f.x_m, f.y_m),
        None,
        None,
        cdd::ValidityDuration(f.validity_s.min(86_400)),
        f.transmission_interval_ms.map(|ms| cdd::TransmissionInterval(ms.clamp(1, 10_000))),
        cdd::StationType(station_type),
    );
    let situation = denm::SituationContainer::new(
        cdd::InformationQuality(7),
        cdd::CauseCode::new(cdd::CauseCodeType(f.cause_code), cdd::SubCauseCodeType(f.sub_cause_code)),
        None,
        None,
    );
    let msg = denm::DENM::new(
        cdd::ItsPduHeader::new(1, 1, cdd::StationID(f.station_id)),
        denm::DecentralizedEnvironmentalNotificationMessage::new(management, Some(situation), None, None),
    );
    msg.encode_to_uper().map_err(|e| EncodeError(format!("DENM: {e}")))
}

/// The DENM of `f` in a GeoBroadcast to `area` from `source`, with the source's packet
/// sequence number and hop limit: the bytes after the LLC/SNAP header on air.
///
/// # Errors
/// The encoder refused a value.
pub fn denm_packet(
    geo: &GeoOrigin,
    f: &DenmFields,
    source: &Position,
    area: Circle,
    sequence_number: u16,
    max_hops: u8,
) -> Result<Vec<u8>, EncodeError> {
    let body = encode_denm(geo, f)?;
    let routing = Routing::GeoBroadcast { area, sequence_number, max_hops, remaining_hops: max_hops };
    gn::packet(source, routing, PORT_DENM, &body)
}

/// A forwarded copy of a GeoNetworking packet: its remaining hop limit (the basic
/// header's fourth byte) one less. None when no hop is left.
#[must_use]
pub fn forwarded(packet: &[u8]) -> Option<Vec<u8>> {
    let rhl = *packet.get(3)?;
    (rhl > 1).then(|| {
        let mut p = packet.to_vec();
        p[3] = rhl - 1;
        p
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_denm_decodes_to_what_it_was_given_and_a_forward_takes_one_hop() {
        let geo = GeoOrigin::new(43.6163, 7.0663);
        let f = DenmFields {
            station_id: 12,
            rsu: true,
            sequence_number: 3,
            detection_ms: 5000,
            reference_ms: 5500,
            x_m: 10.0,
            y_m: 20.0,
            validity_s: 10,
            transmission_interval_ms: Some(500),
            cause_code: 3,
            sub_cause_code: 0,
        };
        let (lat_deg, lon_deg) = geo.to_wgs84(0.0, 0.0);
        let src = Position { node: 12, rsu: true, t_ms: 5500, lat_deg, lon_deg, speed_mps: 0.0, heading_deg: 0.0 };
        let area = Circle { lat_deg, lon_deg, radius_m: 300.0 };
        let bytes = denm_packet(&geo, &f, &src, area, 77, 10).unwrap();
        let Ok(c_its_parser::ItsMessage::DenmV1 { geonetworking: Some(g), etsi, .. }) =
            c_its_parser::de::decode(&bytes, c_its_parser::Headers::GnBtp)
        else {
            panic!("not a DENM")
        };
        assert_eq!(etsi.denm.management.action_id.sequence_number.0, 3);
        assert_eq!(etsi.denm.situation.as_ref().unwrap().event_type.cause_code.0, 3);
        assert_eq!(g.basic().remaining_hop_limit, 10);
        let next = forwarded(&bytes).unwrap();
        assert_eq!(next[3], 9);
        assert_eq!(&next[4..], &bytes[4..]);
        let mut last = bytes.clone();
        last[3] = 1;
        assert!(forwarded(&last).is_none());
    }
}
