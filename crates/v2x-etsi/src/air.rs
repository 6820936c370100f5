//! A frame as ITS-G5 puts it on air and as a capture holds it: the 802.11 OCB QoS data
//! header (wildcard BSSID), LLC/SNAP (EN 302 636-4-1 Annex: ethertype 0x8947 for
//! GeoNetworking), the radiotap header of a capture, and pcap's file and record
//! headers (nanosecond timestamps, link type 127).

use crate::gn::mac_address;

/// 802.11 QoS data header [bytes].
pub const MAC_HEADER_BYTES: u32 = 26;
/// LLC/SNAP header [bytes].
pub const LLC_SNAP_BYTES: u32 = 8;
/// Frame check sequence [bytes] (on air, not in a capture).
pub const FCS_BYTES: u32 = 4;
/// What 802.11 adds to a network packet on air: MAC header, LLC/SNAP and FCS [bytes].
pub const MAC_OVERHEAD_BYTES: u32 = MAC_HEADER_BYTES + LLC_SNAP_BYTES + FCS_BYTES;
/// Ethertype of GeoNetworking.
pub const ETHERTYPE_GN: u16 = 0x8947;
/// Ethertype of what is not ETSI (the `fixed` beacon record, an opaque payload): IEEE
/// 802 local experimental ethertype 1.
pub const ETHERTYPE_LOCAL: u16 = 0x88B5;
/// pcap link type of 802.11 with a radiotap header.
pub const LINKTYPE_IEEE802_11_RADIOTAP: u32 = 127;
/// ITS-G5's control channel (channel 180) [MHz].
pub const CCH_MHZ: u16 = 5900;

/// The pcap file header: nanosecond resolution, snap length 65 535, 802.11 + radiotap.
#[must_use]
pub fn pcap_file_header() -> [u8; 24] {
    let mut h = [0u8; 24];
    h[0..4].copy_from_slice(&0xa1b2_3c4d_u32.to_le_bytes());
    h[4..6].copy_from_slice(&2u16.to_le_bytes());
    h[6..8].copy_from_slice(&4u16.to_le_bytes());
    h[16..20].copy_from_slice(&65_535u32.to_le_bytes());
    h[20..24].copy_from_slice(&LINKTYPE_IEEE802_11_RADIOTAP.to_le_bytes());
    h
}

/// What the radio says about a frame in the capture.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RadioInfo {
    /// PHY data rate [bit/s].
    pub rate_bps: f64,
    /// Transmit power [dBm].
    pub tx_power_dbm: f64,
    /// At a receiver: received power [dBm] and minimum SINR over the frame [dB].
    pub rx: Option<(f64, f64)>,
}

fn dbm_i8(x: f64) -> u8 {
    x.round().clamp(-128.0, 127.0) as i8 as u8
}

/// The radiotap header: flags, rate, channel (5.9 GHz OFDM, half rate: 10 MHz), and
/// either the tx power (a capture of the air) or, at a receiver, the received power as
/// dBm antenna signal, received power minus SINR (noise plus interference) as dBm
/// antenna noise, the tx power, and the SINR as dB antenna signal.
#[must_use]
pub fn radiotap(r: &RadioInfo) -> Vec<u8> {
    // Present bits: 1 flags, 2 rate, 3 channel, 5 dBm signal, 6 dBm noise, 10 dBm tx
    // power, 12 dB signal.
    let present: u32 = if r.rx.is_some() {
        (1 << 1) | (1 << 2) | (1 << 3) | (1 << 5) | (1 << 6) | (1 << 10) | (1 << 12)
    } else {
        (1 << 1) | (1 << 2) | (1 << 3) | (1 << 10)
    };
    let mut h = vec![0u8, 0, 0, 0];
    h.extend_from_slice(&present.to_le_bytes());
    h.push(0); // flags: no FCS in the capture
    h.push((r.rate_bps / 500e3).round().clamp(0.0, 255.0) as u8);
    h.extend_from_slice(&CCH_MHZ.to_le_bytes());
    // 5 GHz spectrum, OFDM, half rate (10 MHz channel).
    h.extend_from_slice(&(0x0100u16 | 0x0040 | 0x4000).to_le_bytes());
    if let Some((rx_dbm, sinr_db)) = r.rx {
        h.push(dbm_i8(rx_dbm));
        h.push(dbm_i8(rx_dbm - sinr_db));
        h.push(dbm_i8(r.tx_power_dbm));
        h.push(sinr_db.round().clamp(0.0, 255.0) as u8);
    } else {
        h.push(dbm_i8(r.tx_power_dbm));
    }
    let len = h.len() as u16;
    h[2..4].copy_from_slice(&len.to_le_bytes());
    h
}

/// The 802.11 QoS data header of a broadcast from node `sender` outside a BSS (OCB:
/// destination and BSSID the wildcard ff:ff:ff:ff:ff:ff), with its sequence number and
/// user priority, then LLC/SNAP with `ethertype`.
#[must_use]
pub fn mac_llc(sender: u32, sequence: u16, user_priority: u8, ethertype: u16) -> Vec<u8> {
    let mut h = Vec::with_capacity((MAC_HEADER_BYTES + LLC_SNAP_BYTES) as usize);
    h.extend_from_slice(&[0x88, 0x00, 0x00, 0x00]); // QoS data, no DS bits; duration 0
    h.extend_from_slice(&[0xff; 6]);
    h.extend_from_slice(&mac_address(sender));
    h.extend_from_slice(&[0xff; 6]);
    h.extend_from_slice(&((sequence & 0x0fff) << 4).to_le_bytes());
    h.extend_from_slice(&[user_priority & 0x07, 0x00]);
    h.extend_from_slice(&[0xaa, 0xaa, 0x03, 0x00, 0x00, 0x00]);
    h.extend_from_slice(&ethertype.to_be_bytes());
    h
}

/// The pcap record header of a `len`-byte frame captured at `t_ns` [ns].
#[must_use]
pub fn pcap_record_header(t_ns: u64, len: usize) -> [u8; 16] {
    let mut h = [0u8; 16];
    h[0..4].copy_from_slice(&((t_ns / 1_000_000_000) as u32).to_le_bytes());
    h[4..8].copy_from_slice(&((t_ns % 1_000_000_000) as u32).to_le_bytes());
    let len = len as u32;
    h[8..12].copy_from_slice(&len.to_le_bytes());
    h[12..16].copy_from_slice(&len.to_le_bytes());
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_headers_have_their_sizes_and_fields() {
        let h = mac_llc(0x0102_0304, 5, 0, ETHERTYPE_GN);
        assert_eq!(h.len() as u32, MAC_HEADER_BYTES + LLC_SNAP_BYTES);
        assert_eq!(&h[10..16], &[0x02, 0x00, 1, 2, 3, 4]);
        assert_eq!(&h[22..24], &[0x50, 0x00]);
        assert_eq!(&h[32..34], &[0x89, 0x47]);
        let r = radiotap(&RadioInfo { rate_bps: 6e6, tx_power_dbm: 23.0, rx: None });
        assert_eq!(r.len(), 15);
        assert_eq!(u16::from_le_bytes([r[2], r[3]]) as usize, r.len());
        assert_eq!(r[9], 12);
        assert_eq!(r[14], 23);
        let r = radiotap(&RadioInfo { rate_bps: 6e6, tx_power_dbm: 23.0, rx: Some((-80.4, 12.2)) });
        assert_eq!(r.len(), 18);
        assert_eq!(r[14] as i8, -80);
        assert_eq!(r[15] as i8, -93);
        assert_eq!(r[17], 12);
    }
}
