//! The quantity parsers (values, ranges, tolerances, units, statistics) on arbitrary text: none may
//! panic, and what parses must print.
#![no_main]

use cvgspec::quantity::{Quantity, Range, Statistic, Tolerance, Unit};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(s) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(q) = Quantity::parse(s) {
        let _ = q.si();
        let _ = q.to_string();
    }
    let _ = Range::parse(s);
    let _ = Tolerance::parse(s);
    if let Ok(u) = Unit::parse(s) {
        let _ = u.to_string();
    }
    let _ = Statistic::parse(s);
});
