//! The data readers of `cvgspec analyze` on arbitrary bytes: CSV (header, columns, numbers, the
//! sample rate from `time_s`) and raw f64/f32 files, within a small sample budget.
#![no_main]

use cvgspec::data::csv::parse_csv;
use cvgspec::data::raw::{RawFormat, read_raw};
use cvgspec::data::sample_rate_from_times;
use libfuzzer_sys::fuzz_target;

/// Small enough that the fuzzer explores the budget refusal as well as the reads.
const BUDGET: usize = 4096;

fuzz_target!(|data: &[u8]| {
    for format in [RawFormat::F64le, RawFormat::F32le] {
        let _ = read_raw(&mut &data[..], data.len() as u64, format, BUDGET);
        // A length that disagrees with the bytes delivered (a file that changed while read).
        let _ = read_raw(&mut &data[..], data.len() as u64 * 2, format, BUDGET);
    }
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(table) = parse_csv(text, BUDGET) else {
        return;
    };
    let _ = table.sample_column(None);
    for h in table.headers().to_vec() {
        let _ = table.texts(&h);
        if let Ok(v) = table.numbers(&h) {
            let _ = sample_rate_from_times(&v, &table.lines());
        }
    }
});
