//! Who may take part in a run, without DDS Security: every protocol message of a run
//! (the scenario, a hello, a step, an answer, a heartbeat, a refusal) carries a tag,
//! HMAC-SHA256 truncated to [`TAG_BYTES`], over the message's type, the GID of the
//! writer that sends it and the message's CDR bytes (with an empty tag), keyed per run
//! from the run secret and the run id.
//!
//! What it gives: a process that does not hold the run's secret cannot announce a node,
//! answer a step, pass for the channel on `/v2x/scenario`, fake a heartbeat or a
//! refusal; a message of another run (another key) or a message captured from one
//! writer and sent again from another (another GID) does not verify; a captured step
//! or answer sent again from the same writer is caught by the protocol's sequence
//! numbers and delivery indices. What it does not give: secrecy (DDS carries the
//! messages in the clear; DDS Security encrypts them), or protection against a process
//! that holds the secret.

use hmac::{Hmac, Mac};
use sha2::Sha256;
use v2x_msgs as msgs;

/// Bytes of a message's tag (HMAC-SHA256 truncated; 128 bits).
pub const TAG_BYTES: usize = 16;
/// The environment variable that gives a run secret when `--run-secret` does not.
pub const SECRET_ENV: &str = "V2X_RUN_SECRET";

/// A run secret: what every process of a split run must share. Shown only as a
/// fingerprint in logs and `Debug`.
#[derive(Clone, PartialEq, Eq)]
pub struct RunSecret(Vec<u8>);

/// A run secret that cannot be used.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("run secret: {0}")]
pub struct SecretError(pub String);

impl RunSecret {
    /// A fresh secret: 32 bytes from the operating system's generator.
    pub fn generate() -> Result<RunSecret, SecretError> {
        let mut b = vec![0u8; 32];
        getrandom::fill(&mut b).map_err(|e| SecretError(format!("no randomness from the OS: {e}")))?;
        Ok(RunSecret(b))
    }

    /// A secret as given on the command line or in [`SECRET_ENV`]: at least 16
    /// printable ASCII characters (64 hex digits from [`RunSecret::to_text`], or any
    /// passphrase), used as they are.
    pub fn parse(text: &str) -> Result<RunSecret, SecretError> {
        let t = text.trim();
        if t.len() < 16 {
            return Err(SecretError(format!("{} characters; at least 16 are needed", t.len())));
        }
        if !t.bytes().all(|b| b.is_ascii_graphic()) {
            return Err(SecretError("only printable ASCII characters without spaces are allowed".into()));
        }
        Ok(RunSecret(t.as_bytes().to_vec()))
    }

    /// The secret as text that [`RunSecret::parse`] takes back (a generated secret as
    /// 64 hex digits).
    pub fn to_text(&self) -> String {
        if self.0.iter().all(u8::is_ascii_graphic) {
            String::from_utf8_lossy(&self.0).into_owned()
        } else {
            self.0.iter().map(|b| format!("{b:02x}")).collect()
        }
    }

    /// A short public fingerprint (8 hex digits), to tell in a log which secret a
    /// process holds without showing it.
    pub fn fingerprint(&self) -> String {
        let mut m = mac(&self.0);
        m.update(b"v2x-emu secret fingerprint");
        m.finalize().into_bytes()[..4].iter().map(|b| format!("{b:02x}")).collect()
    }

    /// The key of run `run_id`.
    pub fn key(&self, run_id: &str) -> RunKey {
        let mut m = mac(&self.to_text().into_bytes());
        m.update(b"v2x-emu run key\0");
        m.update(run_id.as_bytes());
        let mut k = [0u8; 32];
        k.copy_from_slice(&m.finalize().into_bytes());
        RunKey(k)
    }
}

impl std::fmt::Debug for RunSecret {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "RunSecret({})", self.fingerprint())
    }
}

fn mac(key: &[u8]) -> Hmac<Sha256> {
    // HMAC takes a key of any length.
    <Hmac<Sha256> as Mac>::new_from_slice(key).unwrap_or_else(|_| unreachable!("HMAC accepts any key length"))
}

/// The key of one run: tags and checks its protocol messages.
#[derive(Clone)]
pub struct RunKey([u8; 32]);

impl std::fmt::Debug for RunKey {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("RunKey(..)")
    }
}

/// A protocol message that carries a tag.
pub trait Tagged: serde::Serialize {
    /// The ROS 2 type name, part of what is tagged (a tag of one type never verifies
    /// as another).
    const TYPE: &'static str;
    /// The message's tag field.
    fn tag_mut(&mut self) -> &mut Vec<u8>;
}

macro_rules! tagged {
    ($($t:ty),*) => {$(
        impl Tagged for $t {
            const TYPE: &'static str = <$t>::NAME;
            fn tag_mut(&mut self) -> &mut Vec<u8> {
                &mut self.auth
            }
        }
    )*};
}
tagged!(msgs::Uplink, msgs::Downlink, msgs::Heartbeat, msgs::Scenario, msgs::Membership);

thread_local! {
    /// The CDR bytes of the message being tagged: one buffer per thread, reused (the
    /// serialiser writes a field at a time; one MAC update over the whole is faster).
    static CDR: std::cell::RefCell<Vec<u8>> = const { std::cell::RefCell::new(Vec::new()) };
}

impl RunKey {
    /// The MAC of `m` (its tag field empty) sent by `writer`.
    fn compute<M: Tagged>(&self, m: &M, writer: &[u8]) -> Option<Hmac<Sha256>> {
        let mut h = mac(&self.0);
        h.update(M::TYPE.as_bytes());
        h.update(&[0]);
        h.update(&writer[..writer.len().min(16)]);
        CDR.with_borrow_mut(|buf| {
            buf.clear();
            cdr_encoding::to_writer::<M, byteorder::LittleEndian, _>(&mut *buf, m).ok()?;
            h.update(buf);
            Some(())
        })?;
        Some(h)
    }

    /// Tag `m` as sent by the writer `writer` (its GID).
    pub fn seal<M: Tagged>(&self, m: &mut M, writer: &ros2_client::Gid) {
        m.tag_mut().clear();
        let tag = self
            .compute(m, writer.as_bytes())
            .map(|h| h.finalize().into_bytes()[..TAG_BYTES].to_vec())
            .unwrap_or_default();
        *m.tag_mut() = tag;
    }

    /// Whether `m` carries a valid tag for the writer it came from (compared in
    /// constant time).
    pub fn verify<M: Tagged>(&self, m: &mut M, writer: &ros2_client::Gid) -> bool {
        let tag = std::mem::take(m.tag_mut());
        let ok = tag.len() == TAG_BYTES
            && self.compute(m, writer.as_bytes()).is_some_and(|h| h.verify_truncated_left(&tag).is_ok());
        *m.tag_mut() = tag;
        ok
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn gid(b: u8) -> ros2_client::Gid {
        let mut g = [0u8; 16];
        g[0] = b;
        ros2_client::Gid::from(g)
    }

    fn beat(run: &str) -> msgs::Heartbeat {
        msgs::Heartbeat { run_id: run.into(), role: 1, nodes: vec![1, 2], finished: false, auth: vec![] }
    }

    #[test]
    fn a_tag_verifies_only_with_its_key_writer_type_and_content() {
        let s = RunSecret::parse("correct-horse-battery-staple").unwrap();
        let k = s.key("run1");
        let mut m = beat("run1");
        k.seal(&mut m, &gid(1));
        assert_eq!(m.auth.len(), TAG_BYTES);
        assert!(k.verify(&mut m.clone(), &gid(1)));
        assert!(!k.verify(&mut m.clone(), &gid(2)), "another writer");
        assert!(!s.key("run2").verify(&mut m.clone(), &gid(1)), "another run");
        assert!(!RunSecret::parse("another-secret-16+").unwrap().key("run1").verify(&mut m.clone(), &gid(1)));
        let mut changed = m.clone();
        changed.finished = true;
        assert!(!k.verify(&mut changed, &gid(1)), "changed content");
        let mut bare = beat("run1");
        assert!(!k.verify(&mut bare, &gid(1)), "no tag");
        let mut short = m.clone();
        short.auth.truncate(8);
        assert!(!k.verify(&mut short, &gid(1)), "a truncated tag");
    }

    #[test]
    fn secrets_parse_print_and_hide() {
        assert!(RunSecret::parse("short").is_err());
        assert!(RunSecret::parse("has a space in it ok").is_err());
        let g = RunSecret::generate().unwrap();
        let text = g.to_text();
        assert_eq!(text.len(), 64);
        let back = RunSecret::parse(&text).unwrap();
        assert_eq!(back.key("r").0, g.key("r").0, "a printed secret is the same key");
        assert!(!format!("{g:?}").contains(&text[..16]));
        assert_eq!(g.fingerprint().len(), 8);
    }
}
