//! The attribute parser and validator on token streams built from arbitrary
//! bytes: the bytes as Rust source, tokenized, parsed as a `DeriveInput`
//! (a struct with `#[chain(...)]`), and expanded.
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "common.rs"]
mod common;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if common::names_a_special_file(text) {
        return;
    }
    let Ok(tokens) = text.parse::<proc_macro2::TokenStream>() else {
        return;
    };
    let Ok(input) = syn::parse2::<syn::DeriveInput>(tokens) else {
        return;
    };
    common::check_derive(&input);
});
