//! FMU states (`fmi2FMUstate`) and their serialized byte images.
//!
//! A [`Snapshot`] is a heap copy of the model (`clone_box`) plus the layer state (time,
//! machine state, flags) — not the logger, callbacks or instance name. Its first field is a
//! cookie so that the export layer can refuse a pointer that is obviously not one of ours;
//! the GUID inside refuses snapshots of another model.
//!
//! Serialized image (all integers little-endian; no pointers):
//!
//! | offset   | size | field                                             |
//! |----------|------|---------------------------------------------------|
//! | 0        | 8    | magic `b"SRVOFMU\0"`                              |
//! | 8        | 4    | format version (u32, currently 2)                 |
//! | 12       | 4    | GUID length n (u32)                               |
//! | 16       | n    | GUID of the model (UTF-8 bytes)                   |
//! | 16+n     | 8    | payload length m (u64)                            |
//! | 24+n     | 16   | checksum: `fnv1a128(&[payload])` (u128)           |
//! | 40+n     | m    | payload                                           |
//!
//! Payload: layer-state length (u32) + layer state (postcard) + model image
//! (`DynModel::serialize_into`, postcard). The image must be exactly 40+n+m bytes long.

#![forbid(unsafe_code)]

use super::layer::LayerState;
use servo_model::dyn_model::DynModel;
use servo_model::variables::fnv1a128;
use std::fmt;

pub const MAGIC: [u8; 8] = *b"SRVOFMU\0";
/// 2 since the input derivatives (their polynomials are part of HydraulicServo's and
/// TvblfController's state): an image of version 1 is refused with the version message.
pub const FORMAT_VERSION: u32 = 2;
/// Bytes before the GUID.
const FIXED_HEAD: usize = 16;
/// Bytes between the GUID and the payload.
const FIXED_TAIL: usize = 24;
/// First field of every live [`Snapshot`].
pub const SNAPSHOT_COOKIE: u64 = u64::from_le_bytes(*b"SRVOSNAP");

/// One FMU state. `#[repr(C)]` so that the cookie is the first word.
#[repr(C)]
pub struct Snapshot {
    cookie: u64,
    guid: String,
    pub(super) layer: LayerState,
    pub(super) model: Box<dyn DynModel>,
}

impl Snapshot {
    pub fn new(guid: String, layer: LayerState, model: Box<dyn DynModel>) -> Snapshot {
        Snapshot {
            cookie: SNAPSHOT_COOKIE,
            guid,
            layer,
            model,
        }
    }
    pub fn guid(&self) -> &str {
        &self.guid
    }
    pub fn cookie_ok(&self) -> bool {
        self.cookie == SNAPSHOT_COOKIE
    }
    pub fn layer(&self) -> &LayerState {
        &self.layer
    }
    pub fn model(&self) -> &dyn DynModel {
        &*self.model
    }
}

impl Drop for Snapshot {
    /// Clears the cookie, as `Component` does: a pointer to a freed state no longer passes
    /// the cookie check while its memory has not been reused. (Still undefined by
    /// contract: passing a freed state at all; once the allocator reuses the memory the
    /// check can see anything.)
    fn drop(&mut self) {
        // volatile: a plain store right before the free is dead (see the helper)
        super::args::clear_cookie(&mut self.cookie);
    }
}

/// Why a byte image was refused.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ImageError {
    /// Shorter than its header says.
    Truncated {
        needed: usize,
        actual: usize,
    },
    BadMagic,
    UnsupportedVersion(u32),
    /// The image belongs to another model.
    ForeignModel {
        found: String,
        expected: String,
    },
    /// Total length differs from header + payload length.
    LengthMismatch {
        expected: u64,
        actual: usize,
    },
    ChecksumMismatch,
    /// The payload could not be decoded.
    Decode(String),
}

impl fmt::Display for ImageError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ImageError::Truncated { needed, actual } => {
                write!(f, "truncated image: {actual} bytes, the header needs at least {needed}")
            }
            ImageError::BadMagic => f.write_str("not a serialized state of this FMU (bad magic)"),
            ImageError::UnsupportedVersion(v) => write!(
                f,
                "unsupported serialization format version {v} (this FMU reads version {FORMAT_VERSION})"
            ),
            ImageError::ForeignModel { found, expected } => write!(
                f,
                "the state belongs to another model (GUID {found}, this instance is {expected})"
            ),
            ImageError::LengthMismatch { expected, actual } => write!(
                f,
                "length mismatch: the header announces {expected} bytes, {actual} were given"
            ),
            ImageError::ChecksumMismatch => f.write_str("checksum mismatch (corrupted image)"),
            ImageError::Decode(e) => write!(f, "cannot decode the state: {e}"),
        }
    }
}

/// Builds a complete image from a payload.
pub fn encode_image(guid: &str, payload: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(FIXED_HEAD + guid.len() + FIXED_TAIL + payload.len());
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    out.extend_from_slice(guid.as_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&fnv1a128(&[payload]).to_le_bytes());
    out.extend_from_slice(payload);
    out
}

fn take<const N: usize>(bytes: &[u8], at: usize) -> Result<[u8; N], ImageError> {
    bytes
        .get(at..at.saturating_add(N))
        .and_then(|s| <[u8; N]>::try_from(s).ok())
        .ok_or(ImageError::Truncated {
            needed: at.saturating_add(N),
            actual: bytes.len(),
        })
}

/// Checks an image and returns its payload. Never panics.
pub fn decode_image<'a>(bytes: &'a [u8], expected_guid: &str) -> Result<&'a [u8], ImageError> {
    let magic: [u8; 8] = take(bytes, 0)?;
    if magic != MAGIC {
        return Err(ImageError::BadMagic);
    }
    let version = u32::from_le_bytes(take(bytes, 8)?);
    if version != FORMAT_VERSION {
        return Err(ImageError::UnsupportedVersion(version));
    }
    let n = u32::from_le_bytes(take(bytes, 12)?) as usize;
    let guid_end = FIXED_HEAD.saturating_add(n);
    let guid = bytes
        .get(FIXED_HEAD..guid_end)
        .ok_or(ImageError::Truncated {
            needed: guid_end,
            actual: bytes.len(),
        })?;
    if guid != expected_guid.as_bytes() {
        return Err(ImageError::ForeignModel {
            found: String::from_utf8_lossy(guid).into_owned(),
            expected: expected_guid.to_owned(),
        });
    }
    let m = u64::from_le_bytes(take(bytes, guid_end)?);
    let checksum = u128::from_le_bytes(take(bytes, guid_end + 8)?);
    let payload_start = guid_end + FIXED_TAIL;
    let expected_len = (payload_start as u64).saturating_add(m);
    if expected_len != bytes.len() as u64 {
        return Err(ImageError::LengthMismatch {
            expected: expected_len,
            actual: bytes.len(),
        });
    }
    let payload = &bytes[payload_start..];
    if fnv1a128(&[payload]) != checksum {
        return Err(ImageError::ChecksumMismatch);
    }
    Ok(payload)
}

/// Payload = layer length (u32) + layer state + model image.
pub fn encode_payload(layer: &LayerState, model: &dyn DynModel) -> Result<Vec<u8>, String> {
    let layer_bytes = postcard::to_stdvec(layer).map_err(|e| e.to_string())?;
    let mut out = Vec::with_capacity(4 + layer_bytes.len() + 256);
    out.extend_from_slice(&(layer_bytes.len() as u32).to_le_bytes());
    out.extend_from_slice(&layer_bytes);
    model.serialize_into(&mut out)?;
    Ok(out)
}

/// Splits and decodes a payload: the layer state (validated) and the model bytes.
pub fn decode_payload(payload: &[u8]) -> Result<(LayerState, &[u8]), ImageError> {
    let len = u32::from_le_bytes(take(payload, 0)?) as usize;
    let layer_bytes = payload
        .get(4..4usize.saturating_add(len))
        .ok_or_else(|| ImageError::Decode(format!("layer state of {len} bytes truncated")))?;
    let (layer, rest): (LayerState, &[u8]) =
        postcard::take_from_bytes(layer_bytes).map_err(|e| ImageError::Decode(e.to_string()))?;
    if !rest.is_empty() {
        return Err(ImageError::Decode(format!(
            "{} stray bytes after the layer state",
            rest.len()
        )));
    }
    layer.validate().map_err(ImageError::Decode)?;
    Ok((layer, &payload[4 + len..]))
}

#[cfg(test)]
mod tests {
    use super::*;

    const G: &str = "{01234567-89ab-cdef-0123-456789abcdef}";

    #[test]
    fn round_trip() {
        let img = encode_image(G, b"hello payload");
        assert_eq!(&img[..8], b"SRVOFMU\0");
        assert_eq!(decode_image(&img, G).unwrap(), b"hello payload");
        let empty = encode_image(G, b"");
        assert_eq!(decode_image(&empty, G).unwrap(), b"");
    }

    #[test]
    fn every_corrupt_byte_is_caught() {
        let img = encode_image(G, b"some payload bytes");
        for i in 0..img.len() {
            for flip in [0x01u8, 0x80] {
                let mut bad = img.clone();
                bad[i] ^= flip;
                assert!(
                    decode_image(&bad, G).is_err(),
                    "byte {i} flip {flip:#x} accepted"
                );
            }
        }
    }

    #[test]
    fn specific_refusals() {
        let img = encode_image(G, b"payload");
        // truncated anywhere
        for n in 0..img.len() {
            assert!(decode_image(&img[..n], G).is_err(), "prefix {n} accepted");
        }
        assert!(matches!(
            decode_image(&img[..5], G),
            Err(ImageError::Truncated { .. })
        ));
        // trailing byte
        let mut long = img.clone();
        long.push(0);
        assert!(matches!(
            decode_image(&long, G),
            Err(ImageError::LengthMismatch { .. })
        ));
        // magic
        let mut m = img.clone();
        m[0] = b'X';
        assert_eq!(decode_image(&m, G), Err(ImageError::BadMagic));
        // versions: the older one (before the input derivatives) and a newer one
        for other in [FORMAT_VERSION - 1, FORMAT_VERSION + 1] {
            let mut v = img.clone();
            v[8..12].copy_from_slice(&other.to_le_bytes());
            assert_eq!(
                decode_image(&v, G),
                Err(ImageError::UnsupportedVersion(other))
            );
        }
        // foreign GUID
        let other = encode_image("{ffffffff-89ab-cdef-0123-456789abcdef}", b"payload");
        assert!(matches!(
            decode_image(&other, G),
            Err(ImageError::ForeignModel { .. })
        ));
        // checksum
        let mut c = img.clone();
        let last = c.len() - 1;
        c[last] ^= 1;
        assert_eq!(decode_image(&c, G), Err(ImageError::ChecksumMismatch));
        // huge announced lengths do not overflow or allocate
        let mut h = img.clone();
        h[12..16].copy_from_slice(&u32::MAX.to_le_bytes());
        assert!(decode_image(&h, G).is_err());
        let mut p = img.clone();
        let at = FIXED_HEAD + G.len();
        p[at..at + 8].copy_from_slice(&u64::MAX.to_le_bytes());
        assert!(matches!(
            decode_image(&p, G),
            Err(ImageError::LengthMismatch { .. })
        ));
        for e in [ImageError::BadMagic, ImageError::ChecksumMismatch] {
            assert!(!e.to_string().is_empty());
        }
    }

    #[test]
    fn payload_junk_never_panics() {
        for len in 0..64usize {
            let junk: Vec<u8> = (0..len).map(|i| (i * 37 + len) as u8).collect();
            let _ = decode_payload(&junk);
            let mut framed = (len as u32).to_le_bytes().to_vec();
            framed.extend_from_slice(&junk);
            let _ = decode_payload(&framed);
        }
        assert!(decode_payload(&[0xff, 0xff, 0xff, 0xff]).is_err());
    }
}
