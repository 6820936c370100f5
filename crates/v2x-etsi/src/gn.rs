//! GeoNetworking (EN 302 636-4-1 v1.3.1) and BTP (EN 302 636-5-1) headers, through the
//! `geonetworking` crate's types.

use c_its_parser::gn::en302636_4_1 as gn;
use c_its_parser::gn::Encode as _;

use crate::geo::deg_e7;
use crate::EncodeError;

/// BTP-B destination port of the CAM (ETSI TS 103 248).
pub const PORT_CAM: u16 = 2001;
/// BTP-B destination port of the DENM (ETSI TS 103 248).
pub const PORT_DENM: u16 = 2002;

/// The GeoNetworking lifetime byte for 1 s (multiplier 20, base 50 ms), what
/// single-hop CAMs carry.
const LIFETIME_1_S: u8 = 20 << 2;

/// Where a station is and how it moves, for the long position vector of a header.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Position {
    /// The station's node id (its GeoNetworking and MAC address follow from it).
    pub node: u32,
    /// Whether it is a roadside unit (else a passenger car).
    pub rsu: bool,
    /// Timestamp of the position [ms] (the simulated clock, modulo 2³²).
    pub t_ms: u64,
    /// Latitude [deg].
    pub lat_deg: f64,
    /// Longitude [deg].
    pub lon_deg: f64,
    /// Speed [m/s].
    pub speed_mps: f64,
    /// Heading clockwise from north [deg].
    pub heading_deg: f64,
}

/// The locally administered unicast MAC address of node `node`: 02:00 then its id.
#[must_use]
pub fn mac_address(node: u32) -> [u8; 6] {
    let b = node.to_be_bytes();
    [0x02, 0x00, b[0], b[1], b[2], b[3]]
}

fn lpv(p: &Position) -> Result<gn::LongPositionVector, EncodeError> {
    let station_type = if p.rsu { gn::StationType::RoadSideUnit } else { gn::StationType::PassengerCar };
    let address = gn::Address::new(false, station_type, mac_address(p.node));
    // Speed in 0.01 m/s (15 bits, signed), heading in 0.1° (0..3599).
    let speed = (p.speed_mps * 100.0).round().clamp(0.0, 16_383.0) as i16;
    let heading = ((p.heading_deg * 10.0).round() as u16) % 3600;
    gn::LongPositionVector::try_new(
        address,
        gn::Timestamp((p.t_ms % (1 << 32)) as u32),
        deg_e7(p.lat_deg),
        deg_e7(p.lon_deg),
        true,
        speed,
        heading,
    )
    .map_err(|e| EncodeError(format!("GeoNetworking position vector: {e:?}")))
}

/// A circular destination area (a GeoBroadcast's).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Circle {
    /// Centre latitude [deg].
    pub lat_deg: f64,
    /// Centre longitude [deg].
    pub lon_deg: f64,
    /// Radius [m] (at most 65 535).
    pub radius_m: f64,
}

/// How a GeoNetworking packet is sent.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Routing {
    /// Single-hop broadcast (a CAM's).
    SingleHop,
    /// GeoBroadcast to a circle (a DENM's), with the source's sequence number and the
    /// hops left.
    GeoBroadcast {
        /// The area.
        area: Circle,
        /// The source's packet sequence number.
        sequence_number: u16,
        /// Maximum hop limit the source set.
        max_hops: u8,
        /// Remaining hop limit of this copy.
        remaining_hops: u8,
    },
}

/// GeoNetworking + BTP-B + `message` (the facilities PDU, UPER) as one packet: what
/// follows the LLC/SNAP header on air.
///
/// # Errors
/// A header field out of its range (a position vector the crate refuses).
pub fn packet(source: &Position, routing: Routing, port: u16, message: &[u8]) -> Result<Vec<u8>, EncodeError> {
    let source_position_vector = lpv(source)?;
    let (header_type, extended, max_hops, remaining, tc) = match routing {
        Routing::SingleHop => (
            gn::HeaderType::TopologicallyScopedBroadcast(gn::BroadcastType::SingleHop),
            gn::ExtendedHeader::SHB(gn::SingleHopBroadcast { source_position_vector, media_dependent_data: [0; 4] }),
            1,
            1,
            2,
        ),
        Routing::GeoBroadcast { area, sequence_number, max_hops, remaining_hops } => (
            gn::HeaderType::GeoBroadcast(gn::AreaType::Circular),
            gn::ExtendedHeader::GBC(gn::GeoAnycast::new(
                sequence_number,
                source_position_vector,
                deg_e7(area.lat_deg),
                deg_e7(area.lon_deg),
                area.radius_m.round().clamp(0.0, 65_535.0) as u16,
                0,
                0,
            )),
            max_hops,
            remaining_hops,
            1,
        ),
    };
    let basic = gn::BasicHeader::try_new(1, gn::NextAfterBasic::CommonHeader, gn::Lifetime(LIFETIME_1_S), remaining)
        .map_err(|e| EncodeError(format!("GeoNetworking basic header: {e:?}")))?;
    let traffic_class = gn::TrafficClass::try_new(false, false, tc)
        .map_err(|e| EncodeError(format!("GeoNetworking traffic class: {e:?}")))?;
    let mut flags = [false; 8];
    // The first flag bit says the station is mobile.
    flags[0] = !source.rsu;
    let mut btp = Vec::with_capacity(4 + message.len());
    btp.extend_from_slice(&port.to_be_bytes());
    btp.extend_from_slice(&[0, 0]);
    btp.extend_from_slice(message);
    let len = u16::try_from(btp.len()).map_err(|_| EncodeError(format!("a {} byte payload", btp.len())))?;
    let common = gn::CommonHeader::new(gn::NextAfterCommon::BTPB, header_type, traffic_class, flags, len, max_hops);
    let p = c_its_parser::gn::Packet::Unsecured { basic, common, extended: Some(extended), payload: &btp };
    p.encode_to_vec().map_err(|e| EncodeError(format!("GeoNetworking packet: {}", e.message())))
}

/// The BTP-B destination port of a facilities PDU (UPER), from its ITS PDU header's
/// message id: 2001 for a CAM, 2002 for a DENM, 2009 for a CPM (ETSI TS 103 248).
#[must_use]
pub fn port_of(pdu: &[u8]) -> Option<u16> {
    match pdu.get(1)? {
        2 => Some(PORT_CAM),
        1 => Some(PORT_DENM),
        14 => Some(2009),
        _ => None,
    }
}

/// What follows a GeoNetworking packet's headers: the BTP header and the facilities
/// PDU, with the BTP destination port. None if `packet` is not an unsecured
/// GeoNetworking packet carrying BTP.
#[must_use]
pub fn btp_of(packet: &[u8]) -> Option<(u16, &[u8])> {
    use c_its_parser::gn::Decode as _;
    let d = c_its_parser::gn::Packet::decode(packet).ok()?;
    if !matches!(d.decoded.common().next_header, gn::NextAfterCommon::BTPA | gn::NextAfterCommon::BTPB) {
        return None;
    }
    let payload = d.decoded.payload()?;
    let len = usize::from(d.decoded.common().payload_length).min(payload.len());
    let btp = &payload[..len];
    (btp.len() >= 4).then(|| (u16::from_be_bytes([btp[0], btp[1]]), btp))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_btp_part_of_a_packet_is_found_again() {
        let p =
            Position { node: 3, rsu: false, t_ms: 1, lat_deg: 43.6, lon_deg: 7.0, speed_mps: 1.0, heading_deg: 9.0 };
        let pdu = [1u8, 1, 0, 0, 0, 3, 42, 43];
        assert_eq!(port_of(&pdu), Some(PORT_DENM));
        let bytes = packet(&p, Routing::SingleHop, PORT_DENM, &pdu).unwrap();
        let (port, btp) = btp_of(&bytes).unwrap();
        assert_eq!(port, PORT_DENM);
        assert_eq!(&btp[..4], &[0x07, 0xd2, 0, 0]);
        assert_eq!(&btp[4..], &pdu);
        assert!(btp_of(&[0x12, 0, 0]).is_none());
    }
}
