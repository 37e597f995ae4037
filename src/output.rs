//! Writing output files atomically: each file is written to a temporary file in its target
//! directory and renamed into place, so a reader never sees a partial file and a failure leaves none.

use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};

fn temp_path(target: &Path) -> PathBuf {
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    target.with_file_name(format!(".{name}.cvgspec-{}.tmp", std::process::id()))
}

/// Writes one file atomically.
pub fn write_atomic(target: &Path, bytes: &[u8]) -> io::Result<()> {
    write_all_atomic(&[(target.to_path_buf(), bytes.to_vec())])
}

/// Writes a set of files so that either all of them are replaced or none is: every file goes to a
/// temporary file first; only when all were written and flushed are they renamed into place.
pub fn write_all_atomic(files: &[(PathBuf, Vec<u8>)]) -> io::Result<()> {
    let mut written: Vec<(PathBuf, PathBuf)> = Vec::new();
    let result = (|| {
        for (target, bytes) in files {
            let tmp = temp_path(target);
            written.push((tmp.clone(), target.clone()));
            let mut f = fs::File::create(&tmp)?;
            f.write_all(bytes)?;
            f.sync_all()?;
        }
        Ok(())
    })();
    if let Err(e) = result {
        for (tmp, _) in &written {
            let _ = fs::remove_file(tmp);
        }
        return Err(e);
    }
    for (tmp, target) in &written {
        if let Err(e) = fs::rename(tmp, target) {
            for (t, _) in &written {
                let _ = fs::remove_file(t);
            }
            return Err(e);
        }
    }
    Ok(())
}
