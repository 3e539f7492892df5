//! Shared by the parser targets: the directory description paths resolve
//! against, and the check of an expansion.

use std::path::{Path, PathBuf};

/// `tests/ui`, so that the ui tests' `fixtures/arm.urdf` resolve (from the
/// fuzz crate's directory, `fuzz/`, and from the corpus replay's, `tests/`,
/// alike).
pub fn fixtures_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/ui")
}

/// Paths a fuzzer could name that are not description files (endless or
/// huge): the targets skip them, a user would not write them.
pub fn names_a_special_file(text: &str) -> bool {
    ["/dev", "/proc", "/sys", "..", "~"]
        .iter()
        .any(|special| text.contains(special))
}

/// Expands the derive on `input` and checks it: an expansion is a file of
/// Rust items; a failure has at least one error and still expands to items
/// (the errors and the stubs).
pub fn check_derive(input: &syn::DeriveInput) {
    let dir = fixtures_dir();
    match screwgen_codegen::try_derive(input, &dir) {
        Ok(tokens) => {
            syn::parse2::<syn::File>(tokens).expect("the expansion is Rust items");
        }
        Err(failure) => {
            let errors = failure.errors;
            assert!(!errors.is_empty(), "a failure with no error");
            for error in &errors {
                let message = error.to_string();
                assert!(!message.is_empty());
                assert!(!message.ends_with('.'), "trailing period: {message}");
            }
            let tokens = screwgen_codegen::derive_kinematics_in(input, &dir);
            syn::parse2::<syn::File>(tokens).expect("the errors and stubs are Rust items");
        }
    }
}
