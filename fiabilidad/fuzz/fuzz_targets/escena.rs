//! `cargo +nightly fuzz run escena`: bytes cualesquiera como archivo de
//! escena del programa final; lo que prueba es `fiabilidad::check`.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Err(finding) = fiabilidad::check(text) {
            panic!("{}", finding.what);
        }
    }
});
