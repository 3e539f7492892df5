//! The TOML chain reader (`#[chain(file = "..")]`) and the file validator
//! on arbitrary text; a chain that reads is expanded too.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| screwgen_fuzz::toml_chain::run(data));
