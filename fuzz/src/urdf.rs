//! The URDF reader and the file validator on arbitrary text: the first line
//! names the base and tip links, the rest is the URDF. A chain that reads
//! is expanded too (symbolic kinematics and emission).

use screwgen_codegen::__private::source::{chain_from_text, Format};
use screwgen_codegen::__private::validate::Settings;

use super::file_chain;

/// The target's body: libFuzzer's input bytes.
pub fn run(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let (names, urdf) = text.split_once('\n').unwrap_or(("base tool", text));
    let (base, tip) = names.split_once(' ').unwrap_or((names, "tool"));
    let format = Format::Urdf {
        base: base.to_string(),
        tip: tip.to_string(),
    };
    file_chain::check(chain_from_text(urdf, &format, Settings::default()));
}
