//! The TOML chain reader (`#[chain(file = "..")]`) and the file validator
//! on arbitrary text; a chain that reads is expanded too.
#![no_main]

use libfuzzer_sys::fuzz_target;
use screwgen_codegen::__private::source::{chain_from_text, Format};
use screwgen_codegen::__private::validate::Settings;

#[path = "file_chain.rs"]
mod file_chain;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    file_chain::check(chain_from_text(text, &Format::Toml, Settings::default()));
});
