//! Raw little-endian sample files (`f64le`, `f32le`): the `rate` column alone, one float per sample.

use std::io::Read;

use super::{DataError, Samples};

/// The width of a raw sample.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RawFormat {
    F64le,
    F32le,
}

impl RawFormat {
    pub fn width(&self) -> usize {
        match self {
            RawFormat::F64le => 8,
            RawFormat::F32le => 4,
        }
    }
}

/// A raw file that could not be read (exit 2) or holds bad data (exit 1).
#[derive(Debug)]
pub enum RawError {
    Io(std::io::Error),
    Data(DataError),
}

impl std::fmt::Display for RawError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RawError::Io(e) => write!(f, "{e}"),
            RawError::Data(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for RawError {}

/// Reads a raw file of `bytes` bytes from `reader`, checking length, budget and finiteness.
pub fn read_raw(
    reader: &mut impl Read,
    bytes: u64,
    format: RawFormat,
    budget: usize,
) -> Result<Samples, RawError> {
    let width = format.width();
    if !bytes.is_multiple_of(width as u64) {
        return Err(RawError::Data(DataError::TruncatedSample { bytes, width }));
    }
    let count = bytes / width as u64;
    if count > budget as u64 {
        return Err(RawError::Data(DataError::TooManySamples {
            found: count,
            budget,
        }));
    }
    let count = count as usize;
    let mut buf = vec![0u8; 1 << 16];
    let mut index = 0usize;
    let mut out64 = Vec::new();
    let mut out32 = Vec::new();
    match format {
        RawFormat::F64le => out64.reserve_exact(count),
        RawFormat::F32le => out32.reserve_exact(count),
    }
    while index < count {
        let want = ((count - index) * width).min(buf.len());
        reader.read_exact(&mut buf[..want]).map_err(RawError::Io)?;
        for chunk in buf[..want].chunks_exact(width) {
            let finite = match format {
                RawFormat::F64le => {
                    let v = f64::from_le_bytes(chunk.try_into().unwrap_or([0; 8]));
                    out64.push(v);
                    v.is_finite()
                }
                RawFormat::F32le => {
                    let v = f32::from_le_bytes(chunk.try_into().unwrap_or([0; 4]));
                    out32.push(v);
                    v.is_finite()
                }
            };
            if !finite {
                return Err(RawError::Data(DataError::NonFiniteSample { index }));
            }
            index += 1;
        }
    }
    Ok(match format {
        RawFormat::F64le => Samples::F64(out64),
        RawFormat::F32le => Samples::F32(out32),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_and_locates_defects() {
        let bytes: Vec<u8> = [1.5f32, -2.0, f32::NAN]
            .iter()
            .flat_map(|v| v.to_le_bytes())
            .collect();
        let read =
            |n: usize, budget| read_raw(&mut &bytes[..n], n as u64, RawFormat::F32le, budget);
        assert!(matches!(
            read(12, 10),
            Err(RawError::Data(DataError::NonFiniteSample { index: 2 }))
        ));
        assert_eq!(read(8, 10).unwrap(), Samples::F32(vec![1.5, -2.0]));
        assert!(matches!(
            read(7, 10),
            Err(RawError::Data(DataError::TruncatedSample { .. }))
        ));
        assert!(matches!(
            read(8, 1),
            Err(RawError::Data(DataError::TooManySamples { .. }))
        ));
    }
}
