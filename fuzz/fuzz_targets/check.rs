//! The YAML loader, binding, trace and release rules on arbitrary bytes, then every printer: none may
//! panic, and every code emitted must be in the registry.
#![no_main]

use cvgspec::check::{self, Options, rules};
use cvgspec::diagnostic::Severity;
use cvgspec::report;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    for release in [false, true] {
        let options = Options {
            release,
            ..Options::default()
        };
        let reports = vec![check::check("fuzz.yaml", data, options)];
        for d in &reports[0].diagnostics {
            assert!(
                rules::rule_of(d.code).is_some(),
                "unregistered code {}",
                d.code
            );
        }
        let _ = report::human(&reports[0], false);
        let _ = report::json(&reports);
        let _ = report::sarif(&reports);
        let _ = report::junit(&reports, Severity::Error);
    }
});
