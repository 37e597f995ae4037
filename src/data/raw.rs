//! Raw little-endian sample files (`f64le`, `f32le`): the rate channel alone, one float per sample,
//! at a rate the user states. The file is memory-mapped, not read: its pages come from the page
//! cache as they are touched, and passes over it release the pages behind them, so a scan holds a
//! constant window of the file in memory however long it is.

use std::borrow::Cow;
use std::path::Path;

use memmap2::Mmap;

use super::{DataError, ReadError};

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

/// Bytes per pass step: after each, the pages just read are released (a multiple of the page size).
const WINDOW: usize = 1 << 22;

/// A mapped raw sample file, checked: whole samples, within the budget, every sample finite.
pub struct RawFile {
    /// `None` for an empty file (which cannot be mapped).
    map: Option<Mmap>,
    format: RawFormat,
}

/// The samples of a raw file, borrowed from the mapping where the host is little-endian.
pub enum View<'a> {
    F64(Cow<'a, [f64]>),
    F32(Cow<'a, [f32]>),
}

impl RawFile {
    /// Maps `path` and checks it.
    pub fn open(path: &Path, format: RawFormat, budget: usize) -> Result<RawFile, ReadError> {
        let file = std::fs::File::open(path)?;
        let bytes = file.metadata()?.len();
        let width = format.width();
        if !bytes.is_multiple_of(width as u64) {
            return Err(DataError::TruncatedSample { bytes, width }.into());
        }
        let count = bytes / width as u64;
        if count > budget as u64 {
            return Err(DataError::TooManySamples {
                found: count,
                budget,
            }
            .into());
        }
        let map = if bytes == 0 {
            None
        } else {
            // SAFETY: the mapping is read-only and private to this process; the file is an input
            // that the program never writes, and a file changed by another program while it is read
            // is outside what any reader can promise.
            Some(unsafe { Mmap::map(&file)? })
        };
        let raw = RawFile { map, format };
        raw.check_finite()?;
        Ok(raw)
    }

    /// The number of samples.
    pub fn len(&self) -> usize {
        self.bytes().len() / self.format.width()
    }

    /// True for a file of no sample.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    fn bytes(&self) -> &[u8] {
        self.map.as_deref().unwrap_or_default()
    }

    /// Visits the samples in order as f64, window by window, releasing each window's pages after.
    pub fn for_each(&self, mut f: impl FnMut(usize, f64)) {
        let width = self.format.width();
        let bytes = self.bytes();
        let mut index = 0;
        for (w, window) in bytes.chunks(WINDOW).enumerate() {
            for chunk in window.chunks_exact(width) {
                f(index, decode(self.format, chunk));
                index += 1;
            }
            self.release(w * WINDOW, window.len());
        }
    }

    /// The samples widened to f64 (one f64 per sample, nothing else of the file kept in memory).
    pub fn to_f64(&self) -> Vec<f64> {
        let mut out = Vec::with_capacity(self.len());
        self.for_each(|_, v| out.push(v));
        out
    }

    /// The samples in their own width, borrowed from the mapping where the host is little-endian.
    pub fn view(&self) -> View<'_> {
        let bytes = self.bytes();
        match self.format {
            RawFormat::F64le => View::F64(cast::<f64>(bytes, self.format)),
            RawFormat::F32le => View::F32(cast::<f32>(bytes, self.format)),
        }
    }

    /// The first non-finite sample is an error.
    fn check_finite(&self) -> Result<(), DataError> {
        let mut bad = None;
        self.for_each(|i, v| {
            if bad.is_none() && !v.is_finite() {
                bad = Some(i);
            }
        });
        match bad {
            Some(index) => Err(DataError::NonFiniteSample { index }),
            None => Ok(()),
        }
    }

    /// Gives back the pages of `len` bytes at `offset` of the mapping (a no-op where unsupported).
    fn release(&self, offset: usize, len: usize) {
        #[cfg(unix)]
        if let Some(map) = &self.map {
            // SAFETY: the mapping is a read-only file mapping; MADV_DONTNEED drops its resident
            // pages, and a later read faults them in again from the file with the same bytes. No
            // reference into the range outlives this call's callers' use of it (the passes have
            // finished with the window).
            let _ = unsafe {
                map.unchecked_advise_range(memmap2::UncheckedAdvice::DontNeed, offset, len)
            };
        }
    }
}

fn decode(format: RawFormat, chunk: &[u8]) -> f64 {
    match format {
        RawFormat::F64le => f64::from_le(chunk),
        RawFormat::F32le => f64::from(f32::from_le(chunk)),
    }
}

/// A float type a raw file holds.
trait Raw: Copy {
    fn from_le(chunk: &[u8]) -> Self;
}

impl Raw for f64 {
    fn from_le(chunk: &[u8]) -> f64 {
        f64::from_le_bytes(chunk.try_into().unwrap_or([0; 8]))
    }
}

impl Raw for f32 {
    fn from_le(chunk: &[u8]) -> f32 {
        f32::from_le_bytes(chunk.try_into().unwrap_or([0; 4]))
    }
}

/// `bytes` as a slice of `T`: borrowed when the host is little-endian and the bytes are aligned (a
/// mapping starts on a page), else decoded into a copy.
fn cast<T: Raw>(bytes: &[u8], format: RawFormat) -> Cow<'_, [T]> {
    let width = format.width();
    debug_assert_eq!(width, std::mem::size_of::<T>());
    if cfg!(target_endian = "little")
        && (bytes.as_ptr() as usize).is_multiple_of(std::mem::align_of::<T>())
        && bytes.len().is_multiple_of(width)
    {
        // SAFETY: the pointer is aligned for T, the length is a whole number of T, every bit
        // pattern is a valid f32/f64, the host's byte order is the file's, and the slice borrows
        // `bytes` for its lifetime.
        let slice =
            unsafe { std::slice::from_raw_parts(bytes.as_ptr().cast::<T>(), bytes.len() / width) };
        return Cow::Borrowed(slice);
    }
    Cow::Owned(bytes.chunks_exact(width).map(T::from_le).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(values: &[f32], extra: usize) -> tempfile::NamedTempFile {
        let mut bytes: Vec<u8> = values.iter().flat_map(|v| v.to_le_bytes()).collect();
        bytes.extend(std::iter::repeat_n(0, extra));
        let f = tempfile::NamedTempFile::new().unwrap();
        std::fs::write(f.path(), bytes).unwrap();
        f
    }

    fn open(f: &tempfile::NamedTempFile, budget: usize) -> Result<RawFile, DataError> {
        RawFile::open(f.path(), RawFormat::F32le, budget).map_err(|e| match e {
            ReadError::Data(d) => d,
            ReadError::Io(e) => panic!("{e}"),
        })
    }

    #[test]
    fn maps_and_locates_defects() {
        let f = file(&[1.5, -2.0, f32::NAN], 0);
        assert!(matches!(
            open(&f, 10),
            Err(DataError::NonFiniteSample { index: 2 })
        ));
        let f = file(&[1.5, -2.0], 0);
        let raw = open(&f, 10).unwrap();
        assert_eq!(raw.to_f64(), [1.5, -2.0]);
        assert!(matches!(raw.view(), View::F32(v) if v[..] == [1.5, -2.0]));
        assert!(matches!(
            open(&file(&[1.0], 3), 10),
            Err(DataError::TruncatedSample { bytes: 7, .. })
        ));
        assert!(matches!(open(&f, 1), Err(DataError::TooManySamples { .. })));
        assert!(open(&file(&[], 0), 10).unwrap().is_empty());
    }
}
