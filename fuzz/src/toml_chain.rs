//! The TOML chain reader (`#[chain(file = "..")]`) and the file validator
//! on arbitrary text; a chain that reads is expanded too.

use screwgen_codegen::__private::source::{chain_from_text, Format};
use screwgen_codegen::__private::validate::Settings;

use super::file_chain;

/// The target's body: libFuzzer's input bytes.
pub fn run(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    file_chain::check(chain_from_text(text, &Format::Toml, Settings::default()));
}
