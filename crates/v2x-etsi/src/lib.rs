//! ETSI ITS messages as v2x-emu puts them on air.
//!
//! * [`cam`]: the Cooperative Awareness Message (EN 302 637-2), UPER, with its
//!   GeoNetworking single-hop broadcast and BTP-B headers;
//! * [`gn`]: the GeoNetworking (EN 302 636-4-1) and BTP (EN 302 636-5-1) headers;
//! * [`air`]: 802.11 OCB and LLC/SNAP framing, radiotap, and pcap records;
//! * [`geo`]: the area's metres as WGS84.
//!
//! The ASN.1 types and their UPER codec are `c-its-parser`'s (rasn); the headers are
//! the `geonetworking` crate's. Everything here is a pure function over bytes.

pub mod air;
pub mod cam;
pub mod denm;
pub mod geo;
pub mod gn;

/// A value the encoders refused, with what it was.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("cannot encode {0}")]
pub struct EncodeError(pub String);
