//! `PoeChain`, `Joint` and `Se3` deserialization from arbitrary JSON and
//! TOML. What deserializes must serialize and read back (a chain that reads
//! is valid, so its numbers are finite and its JSON has no `null`).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| screwgen_fuzz::poe_serde::run(data));
