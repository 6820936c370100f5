//! Randomness derived from the one master seed.
//!
//! Every node owns its own streams (mobility, MAC) and every (link, frame) pair gets
//! its own counter-based draw, so no draw depends on how other nodes are scheduled:
//! the same config and seed give the same numbers on any transport.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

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
    /// The error curve's decode draw of one (transmission, receiver) reception.
    Decode = 4,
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
    ChaCha8Rng::seed_from_u64(derive(seed, stream, &[u64::from(node)]))
}

/// The key of one transmission: (transmitter, its n-th transmission). Each of its
/// links then draws from [`LinkRng::new`]`(frame_key, receiver)`.
#[inline]
pub fn frame_key(seed_key: u64, tx: u32, tx_seq: u64) -> u64 {
    mix64(seed_key ^ mix64(tx_seq ^ (u64::from(tx) << 40)))
}

/// The draws of one (transmission, receiver) link: a counter-based stream, the k-th
/// draw being `mix64(key + k·γ)` for the link's own key (SplitMix64's output function
/// over a Weyl sequence). One mixing round seeds a link and one produces each 64-bit
/// draw, so a link's numbers depend only on (seed, transmitter, transmission,
/// receiver), never on the order in which links are evaluated or on the thread that
/// evaluates them.
#[derive(Debug, Clone)]
pub struct LinkRng {
    state: u64,
}

impl LinkRng {
    /// The stream of receiver `rx` of the transmission keyed `frame_key`.
    #[inline]
    pub fn new(frame_key: u64, rx: u32) -> LinkRng {
        LinkRng { state: mix64(frame_key ^ u64::from(rx).wrapping_mul(0xD6E8_FEB8_6659_FD93)) }
    }
}

impl rand::RngCore for LinkRng {
    #[inline]
    fn next_u32(&mut self) -> u32 {
        (self.next_u64() >> 32) as u32
    }
    #[inline]
    fn next_u64(&mut self) -> u64 {
        // Advance the Weyl sequence; mix64 finalises (after its own fixed offset).
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        mix64(self.state)
    }
    fn fill_bytes(&mut self, dst: &mut [u8]) {
        for chunk in dst.chunks_mut(8) {
            let v = self.next_u64().to_le_bytes();
            chunk.copy_from_slice(&v[..chunk.len()]);
        }
    }
}

/// The draws of one (transmitter, its n-th transmission, receiver) link.
#[inline]
pub fn link_rng(seed_key: u64, tx: u32, tx_seq: u64, rx: u32) -> LinkRng {
    LinkRng::new(frame_key(seed_key, tx, tx_seq), rx)
}

/// The key that [`link_rng`] starts from.
pub fn link_key(seed: u64) -> u64 {
    derive(seed, Stream::Link, &[])
}

/// The key that the error curve's decode draws start from (as [`link_key`], with
/// [`Stream::Decode`]: a reception's draw is apart from its link's).
pub fn decode_key(seed: u64) -> u64 {
    derive(seed, Stream::Decode, &[])
}

/// A hasher for small integer keys (node ids): one [`mix64`] round instead of SipHash.
/// Not for keys an outsider chooses; ours are node ids of the scenario.
#[derive(Debug, Clone, Copy, Default)]
pub struct IdHasher(u64);

impl std::hash::Hasher for IdHasher {
    fn finish(&self) -> u64 {
        mix64(self.0)
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0 << 8 | u64::from(b)).rotate_left(5);
        }
    }
    fn write_u32(&mut self, i: u32) {
        self.0 = self.0.rotate_left(32) ^ u64::from(i);
    }
    fn write_u64(&mut self, i: u64) {
        self.0 ^= i;
    }
}

/// A hash map keyed by node ids (deterministic, fast; see [`IdHasher`]).
pub type IdHashMap<K, V> = std::collections::HashMap<K, V, std::hash::BuildHasherDefault<IdHasher>>;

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
        let w: f64 = link_rng(k, 1, 2, 4).random();
        assert_ne!(x, w);
    }

    #[test]
    fn link_draws_are_uniform_and_uncorrelated_across_receivers() {
        // Mean and variance of U(0, 1) from many short streams (the way links use them),
        // and the correlation of first draws of neighbouring receivers: 5σ bounds.
        let k = link_key(3);
        let n = 200_000u32;
        let (mut s, mut s2, mut sxy) = (0.0, 0.0, 0.0);
        let mut prev: f64 = link_rng(k, 7, 0, 0).random();
        for rx in 1..=n {
            let x: f64 = link_rng(k, 7, 0, rx).random();
            s += x;
            s2 += x * x;
            sxy += (x - 0.5) * (prev - 0.5);
            prev = x;
        }
        let nf = f64::from(n);
        let mean = s / nf;
        let var = s2 / nf - mean * mean;
        assert!((mean - 0.5).abs() < 5.0 * (1.0 / 12.0 / nf).sqrt(), "mean {mean}");
        assert!((var - 1.0 / 12.0).abs() < 5.0 * (1.0 / 180.0 / nf).sqrt(), "variance {var}");
        let corr = sxy / nf / (1.0 / 12.0);
        assert!(corr.abs() < 5.0 / nf.sqrt(), "lag-1 correlation {corr}");
    }
}
