//! CDR, as DDS and rosbag2 recordings carry messages: little-endian, behind the 4-byte
//! encapsulation header.

use serde::de::DeserializeOwned;
use serde::Serialize;

/// A message as CDR bytes (little-endian, with the 4-byte encapsulation header).
pub fn to_bytes<T: Serialize>(m: &T) -> Vec<u8> {
    let mut v = vec![0x00, 0x01, 0x00, 0x00]; // CDR little-endian encapsulation
                                              // Serialising our own plain structs into memory cannot fail.
    v.extend(cdr_encoding::to_vec::<T, byteorder::LittleEndian>(m).unwrap_or_default());
    v
}

/// Why bytes are not a message of the type asked for.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("not a CDR message of this type: {0}")]
pub struct CdrError(pub String);

/// Decode a CDR (little-endian) message body, without the encapsulation header, as
/// RustDDS hands it to a reader: for fuzzing and tests of what the readers accept.
pub fn from_le_bytes<T: DeserializeOwned>(b: &[u8]) -> Result<T, CdrError> {
    cdr_encoding::from_bytes::<T, byteorder::LittleEndian>(b).map(|(t, _)| t).map_err(|e| CdrError(e.to_string()))
}
