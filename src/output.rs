//! Writing output files atomically: each file is written to a temporary file in its target
//! directory and renamed into place, so a reader never sees a partial file and a failure leaves none.
//!
//! A set of files (the documents of one `render`) is all-or-nothing: every file is written and
//! flushed before any is renamed, and should a rename still fail (a directory in the way, say), the
//! files already renamed are put back as they were.

use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// A hidden sibling of `target` for this process: `.NAME.cvgspec-PID.SUFFIX`.
fn sibling(target: &Path, suffix: &str) -> PathBuf {
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    target.with_file_name(format!(".{name}.cvgspec-{}.{suffix}", std::process::id()))
}

/// Writes one file atomically.
pub fn write_atomic(target: &Path, bytes: &[u8]) -> io::Result<()> {
    write_all_atomic(&[(target.to_path_buf(), bytes.to_vec())])
}

/// One file of a set on its way into place.
struct Pending {
    tmp: PathBuf,
    target: PathBuf,
    /// Where the file the target replaced was moved, until the whole set is in place.
    backup: Option<PathBuf>,
    renamed: bool,
}

/// Writes a set of files so that either all of them are replaced or none is: every file goes to a
/// temporary file first; only when all were written and flushed are they renamed into place, and a
/// failed rename restores the files replaced before it.
pub fn write_all_atomic(files: &[(PathBuf, Vec<u8>)]) -> io::Result<()> {
    let mut pending: Vec<Pending> = Vec::new();
    let written = (|| {
        for (target, bytes) in files {
            let tmp = sibling(target, "tmp");
            pending.push(Pending {
                tmp: tmp.clone(),
                target: target.clone(),
                backup: None,
                renamed: false,
            });
            let mut f = fs::File::create(&tmp)?;
            f.write_all(bytes)?;
            f.sync_all()?;
        }
        Ok(())
    })();
    if let Err(e) = written {
        for p in &pending {
            let _ = fs::remove_file(&p.tmp);
        }
        return Err(e);
    }
    let placed = (|| {
        for p in pending.iter_mut() {
            if fs::symlink_metadata(&p.target).is_ok_and(|m| m.is_file()) {
                let backup = sibling(&p.target, "bak");
                fs::rename(&p.target, &backup)?;
                p.backup = Some(backup);
            }
            fs::rename(&p.tmp, &p.target)?;
            p.renamed = true;
        }
        Ok(())
    })();
    match placed {
        Ok(()) => {
            for p in &pending {
                if let Some(b) = &p.backup {
                    let _ = fs::remove_file(b);
                }
            }
            Ok(())
        }
        Err(e) => {
            for p in pending.iter().rev() {
                if p.renamed {
                    let _ = fs::remove_file(&p.target);
                } else {
                    let _ = fs::remove_file(&p.tmp);
                }
                if let Some(b) = &p.backup {
                    let _ = fs::rename(b, &p.target);
                }
            }
            Err(e)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn a_set_replaces_every_file_and_leaves_no_temporary() {
        let dir = tempfile::tempdir().unwrap();
        fs::write(dir.path().join("a.md"), "old a").unwrap();
        let set = vec![
            (dir.path().join("a.md"), b"new a".to_vec()),
            (dir.path().join("b.md"), b"new b".to_vec()),
        ];
        write_all_atomic(&set).unwrap();
        assert_eq!(names(dir.path()), ["a.md", "b.md"]);
        assert_eq!(fs::read(dir.path().join("a.md")).unwrap(), b"new a");
        assert_eq!(fs::read(dir.path().join("b.md")).unwrap(), b"new b");
    }

    #[test]
    fn a_file_that_cannot_be_created_leaves_the_set_untouched() {
        let dir = tempfile::tempdir().unwrap();
        fs::write(dir.path().join("a.md"), "old a").unwrap();
        let set = vec![
            (dir.path().join("a.md"), b"new a".to_vec()),
            (dir.path().join("missing/b.md"), b"new b".to_vec()),
        ];
        assert!(write_all_atomic(&set).is_err());
        assert_eq!(names(dir.path()), ["a.md"]);
        assert_eq!(fs::read(dir.path().join("a.md")).unwrap(), b"old a");
    }

    #[test]
    fn a_failed_rename_restores_the_files_already_replaced() {
        let dir = tempfile::tempdir().unwrap();
        fs::write(dir.path().join("a.md"), "old a").unwrap();
        // A non-empty directory where the second file should go: its rename fails after the first
        // file was already in place.
        fs::create_dir(dir.path().join("b.md")).unwrap();
        fs::write(dir.path().join("b.md/keep"), "x").unwrap();
        let set = vec![
            (dir.path().join("a.md"), b"new a".to_vec()),
            (dir.path().join("b.md"), b"new b".to_vec()),
            (dir.path().join("c.md"), b"new c".to_vec()),
        ];
        assert!(write_all_atomic(&set).is_err());
        assert_eq!(names(dir.path()), ["a.md", "b.md"]);
        assert_eq!(fs::read(dir.path().join("a.md")).unwrap(), b"old a");
        assert_eq!(fs::read(dir.path().join("b.md/keep")).unwrap(), b"x");
    }
}
