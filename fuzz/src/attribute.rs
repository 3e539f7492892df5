//! The attribute parser and validator on token streams built from arbitrary
//! bytes: the bytes as Rust source, tokenized, parsed as a `DeriveInput`
//! (a struct with `#[chain(...)]`), and expanded.

use super::common;

/// The target's body: libFuzzer's input bytes.
pub fn run(data: &[u8]) {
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
}
