//! Randomness derived from the one master seed.
//!
//! Every node owns its own streams (mobility, MAC) and every (link, frame) pair gets
//! its own counter-based draw, so no draw depends on how other nodes are scheduled:
//! the same config and seed give the same numbers on any transport.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_pcg::Pcg64Mcg;

/// What a derived stream is for; part of its derivation key.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u64)]
pub enum Stream {
    /// Vehicle placement, speeds and turns.
    Mobility = 1,
    /// Beacon offsets and backoff draws of a node.
    Mac = 2,
    /// LOS state and shadowing of one (transmission, receiver) link.
    Link = 3,
}

/// One round of the SplitMix64 finaliser: a bijective 64-bit mixer.
#[inline]
pub fn mix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A 64-bit key from the master seed, the stream kind and its indices.
pub fn derive(seed: u64, stream: Stream, indices: &[u64]) -> u64 {
    let mut h = mix64(seed ^ mix64(stream as u64));
    for &i in indices {
        h = mix64(h ^ i);
    }
    h
}

/// The node's own stream of the given kind (ChaCha8, seeded from the derived key).
pub fn node_rng(seed: u64, stream: Stream, node: u32) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(derive(seed, stream, &[node as u64]))
}

/// The draws of one (transmitter, its n-th transmission, receiver) link.
#[inline]
pub fn link_rng(seed_key: u64, tx: u32, tx_seq: u64, rx: u32) -> Pcg64Mcg {
    let k = mix64(mix64(seed_key ^ tx_seq) ^ ((tx as u64) << 32 | rx as u64));
    Pcg64Mcg::new(((k as u128) << 64) | mix64(k) as u128 | 1)
}

/// The key that [`link_rng`] starts from.
pub fn link_key(seed: u64) -> u64 {
    derive(seed, Stream::Link, &[])
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::Rng;

    #[test]
    fn streams_are_distinct_and_repeatable() {
        let a: u64 = node_rng(1, Stream::Mac, 0).random();
        let b: u64 = node_rng(1, Stream::Mac, 0).random();
        let c: u64 = node_rng(1, Stream::Mac, 1).random();
        let d: u64 = node_rng(1, Stream::Mobility, 0).random();
        let e: u64 = node_rng(2, Stream::Mac, 0).random();
        assert_eq!(a, b);
        assert_ne!(a, c);
        assert_ne!(a, d);
        assert_ne!(a, e);
        let k = link_key(7);
        let x: f64 = link_rng(k, 1, 2, 3).random();
        let y: f64 = link_rng(k, 1, 2, 3).random();
        let z: f64 = link_rng(k, 1, 3, 3).random();
        assert_eq!(x, y);
        assert_ne!(x, z);
    }
}
