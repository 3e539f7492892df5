//! The compile-time TOML tree reader (`#[chain(file = "tree.toml")]` with
//! `[[frames]]`) and its validation on arbitrary text: no panic, no hang,
//! and every problem placed inside the text.

use screwgen_codegen::__private::description::{tree_from_toml, Diagnostic};
use screwgen_codegen::__private::validate::{validate_tree_description, Settings};

fn check_places(text: &str, diagnostics: &[Diagnostic]) {
    assert!(!diagnostics.is_empty());
    let lines = text.split('\n').count();
    for diagnostic in diagnostics {
        assert!(!diagnostic.message.is_empty());
        if let Some(at) = diagnostic.location {
            assert!(at.line >= 1 && at.line <= lines, "{at:?} of {lines} lines");
            assert!(at.column >= 1);
        }
    }
}

/// The target's body: libFuzzer's input bytes.
pub fn run(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match tree_from_toml(text) {
        Err(diagnostics) => check_places(text, &diagnostics),
        Ok(description) => match validate_tree_description(&description, Settings::default()) {
            Err(diagnostics) => check_places(text, &diagnostics),
            Ok(tree) => {
                assert_eq!(tree.joints.len(), description.joints.len());
                assert_eq!(tree.frames.len(), description.frames.len());
            }
        },
    }
}
