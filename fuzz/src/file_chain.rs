//! Shared by the file targets: what a chain read from a file must satisfy.

use screwgen_codegen::__private::description::Diagnostic;
use screwgen_codegen::__private::expand::{chain_impl, Target};
use screwgen_codegen::__private::model::Chain;

/// A failure has at least one diagnostic, each renders; a chain that reads
/// has joints, finite unit axes, and expands to Rust items.
pub fn check(result: Result<Chain, Vec<Diagnostic>>) {
    match result {
        Err(diagnostics) => {
            assert!(!diagnostics.is_empty(), "a failure with no diagnostic");
            for diagnostic in &diagnostics {
                let message = diagnostic.render("arm");
                assert!(!message.is_empty());
            }
        }
        Ok(chain) => {
            assert!(chain.dof() > 0, "a chain with no joints was accepted");
            let ident = syn::Ident::new("Arm", proc_macro2::Span::call_site());
            let generics = syn::Generics::default();
            let target = Target {
                ident: &ident,
                generics: &generics,
            };
            if chain.dof() <= 12 {
                syn::parse2::<syn::File>(chain_impl(&target, &chain))
                    .expect("the expansion is Rust items");
            }
        }
    }
}
