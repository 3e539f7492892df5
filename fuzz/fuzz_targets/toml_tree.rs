//! The compile-time TOML tree reader (`#[chain(file = "tree.toml")]` with
//! `[[frames]]`) and its validation on arbitrary text: no panic, no hang,
//! and every problem placed inside the text.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| screwgen_fuzz::toml_tree::run(data));
