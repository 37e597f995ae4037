//! `render` on arbitrary bytes: whatever loads and binds is traced and rendered in every format, as a
//! draft (placeholders for empty blanks); rendering may refuse with a typed error but never panic, and
//! the same input must give the same bytes twice.
#![no_main]

use cvgspec::render::{self, Format, Options};
use cvgspec::{spec, trace};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let loaded = spec::load("fuzz.yaml", data, spec::Limits::default());
    let Some(s) = loaded.spec else { return };
    let (entries, _) = trace::trace(&s);
    let options = Options {
        formats: vec![Format::Markdown, Format::Html, Format::Csv],
        draft: true,
        templates: None,
    };
    let first = render::render(&s, &entries, &options);
    let second = render::render(&s, &entries, &options);
    match (first, second) {
        (Ok(a), Ok(b)) => assert_eq!(a.files, b.files, "render is not deterministic"),
        (Err(_), Err(_)) => {}
        _ => panic!("render succeeded once and failed once on the same input"),
    }
});
