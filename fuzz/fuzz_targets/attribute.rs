//! The attribute parser and validator on token streams built from arbitrary
//! bytes: the bytes as Rust source, tokenized, parsed as a `DeriveInput`
//! (a struct with `#[chain(...)]`), and expanded.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| screwgen_fuzz::attribute::run(data));
