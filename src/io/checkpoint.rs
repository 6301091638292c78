//! Checkpoints: the state of a long run on disk, so a killed run resumes
//! where it stopped, bit for bit.
//!
//! File layout (little-endian):
//!
//! | bytes | content |
//! |---|---|
//! | 8 | magic `KSPRAYCK` |
//! | 4 | format version (1) |
//! | 8 | header length $h$ |
//! | $h$ | header, JSON: label, time, step, fingerprint, components, number of values |
//! | 8 × values | the state, `f64` |
//! | 8 | FNV-1a 64-bit checksum of header and state bytes |
//!
//! Writing goes to a temporary file in the same directory that is then
//! renamed over the target, so a crash during the write leaves the previous
//! checkpoint intact. Reading checks magic, version, lengths and checksum;
//! [`Checkpoint::expect`] checks that the file belongs to the run (the
//! discretisation's fingerprint, e.g. [`crate::dg::Dg::fingerprint`]).
//! FNV-1a: G. Fowler, L. C. Noll, K.-P. Vo, D. Eastlake, *The FNV
//! Non-Cryptographic Hash Algorithm*, IETF draft-eastlake-fnv (2019).

use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use thiserror::Error;

const MAGIC: &[u8; 8] = b"KSPRAYCK";
const VERSION: u32 = 1;

/// Errors reading or writing checkpoints.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum CheckpointError {
    /// The file could not be read or written.
    #[error("{path}: {reason}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating system's message.
        reason: String,
    },
    /// The file is not a valid checkpoint (truncated, corrupted, other format).
    #[error("{path} is not a valid checkpoint: {reason}")]
    Format {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        reason: String,
    },
    /// The checkpoint belongs to another run.
    #[error("checkpoint does not match this run: `{field}` is {found}, expected {expected}")]
    Mismatch {
        /// The field that differs.
        field: &'static str,
        /// This run's value.
        expected: String,
        /// The file's value.
        found: String,
    },
}

/// A saved state.
#[derive(Clone, Debug, PartialEq)]
pub struct Checkpoint {
    /// What was saved (free text, e.g. the scene name).
    pub label: String,
    /// Simulation time (s).
    pub time: f64,
    /// Steps taken.
    pub step: u64,
    /// Fingerprint of the discretisation the state belongs to.
    pub fingerprint: u64,
    /// Values per node (`NV`).
    pub components: usize,
    /// The state, flattened.
    pub values: Vec<f64>,
}

#[derive(Serialize, Deserialize)]
struct Header {
    label: String,
    time: f64,
    step: u64,
    fingerprint: u64,
    components: usize,
    values: usize,
}

/// FNV-1a 64-bit hash of `bytes`, continuing from `state` (start with [`FNV_OFFSET`]).
pub fn fnv1a(state: u64, bytes: &[u8]) -> u64 {
    bytes.iter().fold(state, |h, &b| (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3))
}

/// The FNV-1a 64-bit offset basis.
pub const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;

impl Checkpoint {
    /// A checkpoint of the nodal state `u` (copied).
    pub fn of_state<const NV: usize>(label: &str, time: f64, step: u64, fingerprint: u64, u: &[[f64; NV]]) -> Self {
        Self { label: label.into(), time, step, fingerprint, components: NV, values: u.as_flattened().to_vec() }
    }

    /// The state as nodes of `NV` values, or a mismatch error.
    pub fn state<const NV: usize>(&self) -> Result<Vec<[f64; NV]>, CheckpointError> {
        if self.components != NV || !self.values.len().is_multiple_of(NV) {
            return Err(mismatch("components", NV, self.components));
        }
        Ok(self.values.chunks_exact(NV).map(|c| std::array::from_fn(|k| c[k])).collect())
    }

    /// Checks that the file belongs to a run with this `fingerprint`,
    /// `components` per node and `values` values in all.
    pub fn expect(&self, fingerprint: u64, components: usize, values: usize) -> Result<(), CheckpointError> {
        if self.fingerprint != fingerprint {
            return Err(mismatch("fingerprint", format!("{fingerprint:#018x}"), format!("{:#018x}", self.fingerprint)));
        }
        if self.components != components {
            return Err(mismatch("components", components, self.components));
        }
        if self.values.len() != values {
            return Err(mismatch("values", values, self.values.len()));
        }
        Ok(())
    }

    /// Writes the checkpoint to `path` (atomically: temporary file, then
    /// rename). A non-finite time or value, or values that are not whole
    /// nodes of `components`, are refused: a run resumed from it could not go on.
    pub fn write(&self, path: &Path) -> Result<(), CheckpointError> {
        if !self.time.is_finite() {
            return Err(CheckpointError::Format {
                path: path.into(),
                reason: format!("time {} is not finite", self.time),
            });
        }
        if self.components == 0 || !self.values.len().is_multiple_of(self.components) {
            return Err(CheckpointError::Format {
                path: path.into(),
                reason: format!("{} values are not whole nodes of {} components", self.values.len(), self.components),
            });
        }
        self.check_finite(path)?;
        let header = Header {
            label: self.label.clone(),
            time: self.time,
            step: self.step,
            fingerprint: self.fingerprint,
            components: self.components,
            values: self.values.len(),
        };
        let header = serde_json::to_vec(&header).expect("a header of plain fields serialises");
        let mut bytes = Vec::with_capacity(28 + header.len() + 8 * self.values.len());
        bytes.extend_from_slice(MAGIC);
        bytes.extend_from_slice(&VERSION.to_le_bytes());
        bytes.extend_from_slice(&(header.len() as u64).to_le_bytes());
        bytes.extend_from_slice(&header);
        let body = bytes.len();
        for v in &self.values {
            bytes.extend_from_slice(&v.to_le_bytes());
        }
        let sum = fnv1a(fnv1a(FNV_OFFSET, &header), &bytes[body..]);
        bytes.extend_from_slice(&sum.to_le_bytes());
        let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("checkpoint");
        let tmp = path.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
        let io = |p: &Path, e: std::io::Error| CheckpointError::Io { path: p.into(), reason: e.to_string() };
        std::fs::write(&tmp, &bytes).map_err(|e| io(&tmp, e))?;
        std::fs::rename(&tmp, path).map_err(|e| {
            let _ = std::fs::remove_file(&tmp);
            io(path, e)
        })
    }

    /// Reads and verifies a checkpoint.
    pub fn read(path: &Path) -> Result<Self, CheckpointError> {
        let bytes =
            std::fs::read(path).map_err(|e| CheckpointError::Io { path: path.into(), reason: e.to_string() })?;
        let bad = |reason: String| CheckpointError::Format { path: path.into(), reason };
        let take = |at: usize, n: usize| {
            at.checked_add(n).and_then(|end| bytes.get(at..end)).ok_or_else(|| bad(format!("truncated at byte {at}")))
        };
        if take(0, 8)? != MAGIC {
            return Err(bad("no kinspray checkpoint magic".into()));
        }
        let version = u32::from_le_bytes(take(8, 4)?.try_into().expect("4 bytes"));
        if version != VERSION {
            return Err(bad(format!("format version {version}, this build reads {VERSION}")));
        }
        let h = usize::try_from(u64::from_le_bytes(take(12, 8)?.try_into().expect("8 bytes")))
            .map_err(|_| bad("header length overflows".into()))?;
        let header_bytes = take(20, h)?;
        let header: Header = serde_json::from_slice(header_bytes).map_err(|e| bad(format!("header: {e}")))?;
        let body = 20 + h;
        let len = header.values.checked_mul(8).ok_or_else(|| bad("value count overflows".into()))?;
        let data = take(body, len)?;
        let stored = u64::from_le_bytes(take(body + len, 8)?.try_into().expect("8 bytes"));
        if bytes.len() != body + len + 8 {
            return Err(bad(format!("{} bytes after the checksum", bytes.len() - (body + len + 8))));
        }
        if fnv1a(fnv1a(FNV_OFFSET, header_bytes), data) != stored {
            return Err(bad("checksum mismatch (corrupted file)".into()));
        }
        let values = data.chunks_exact(8).map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes"))).collect();
        let cp = Self {
            label: header.label,
            time: header.time,
            step: header.step,
            fingerprint: header.fingerprint,
            components: header.components,
            values,
        };
        if cp.components == 0 || !cp.values.len().is_multiple_of(cp.components) || !cp.time.is_finite() {
            return Err(bad(format!(
                "{} values of {} components at time {} do not make a state",
                cp.values.len(),
                cp.components,
                cp.time
            )));
        }
        cp.check_finite(path)?;
        Ok(cp)
    }

    fn check_finite(&self, path: &Path) -> Result<(), CheckpointError> {
        match self.values.iter().position(|v| !v.is_finite()) {
            Some(i) => Err(CheckpointError::Format {
                path: path.into(),
                reason: format!(
                    "value {i} (node {}, component {}) is {}: a non-finite state cannot be resumed",
                    i / self.components,
                    i % self.components,
                    self.values[i]
                ),
            }),
            None => Ok(()),
        }
    }
}

fn mismatch(field: &'static str, expected: impl ToString, found: impl ToString) -> CheckpointError {
    CheckpointError::Mismatch { field, expected: expected.to_string(), found: found.to_string() }
}
