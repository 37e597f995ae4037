//! The data readers of `cvgspec analyze` on arbitrary bytes: CSV (header, channels, numbers, the
//! time channel and a frame counter under each gap policy) and raw f64/f32 files, within a small
//! sample budget.
#![no_main]

use cvgspec::data::csv::{CsvOptions, CsvRows, Kind, read_table};
use cvgspec::data::frames::{FrameCounter, GapPolicy};
use cvgspec::data::raw::{RawFile, RawFormat};
use cvgspec::data::record::{Record, RecordSpec};
use cvgspec::data::Decimal;
use libfuzzer_sys::fuzz_target;

/// Small enough that the fuzzer explores the budget refusal as well as the reads.
const BUDGET: usize = 4096;

fuzz_target!(|data: &[u8]| {
    // raw files are mapped from a path: one scratch file per fuzzing process
    let scratch = std::env::temp_dir().join(format!("cvgspec-fuzz-raw-{}", std::process::id()));
    if std::fs::write(&scratch, data).is_ok() {
        for format in [RawFormat::F64le, RawFormat::F32le] {
            let _ = RawFile::open(&scratch, format, BUDGET).map(|r| r.to_f64());
        }
    }
    let owned = data.to_vec();
    for decimal in [Decimal::Point, Decimal::Comma] {
        for policy in [GapPolicy::Error, GapPolicy::Split, GapPolicy::Fill] {
            let options = CsvOptions {
                delimiter: None,
                decimal,
                budget: BUDGET,
            };
            let Ok(rows) = CsvRows::new(std::io::Cursor::new(owned.clone()), options) else {
                continue;
            };
            let spec = RecordSpec {
                rate: None,
                time: Some(None),
                frames: Some(FrameCounter {
                    column: "frame".into(),
                    modulus: Some(16),
                    policy,
                }),
            };
            if let Ok(r) = Record::read(rows, &spec) {
                let _ = r.sample_rate();
            }
        }
    }
    if let Ok(rows) = CsvRows::new(std::io::Cursor::new(owned), CsvOptions::new(BUDGET)) {
        let _ = read_table(rows, &[("output", Kind::Number, true), ("segment", Kind::Text, true)]);
    }
});
