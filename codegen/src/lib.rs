//! The screwgen code generator as a library.
//!
//! `#[derive(Kinematics)]` (crate `screwgen-macros`) is a thin wrapper around
//! [`derive_kinematics`]. The pipeline has four stages, each a pure function:
//!
//! 1. [`parse`]: the `#[chain(...)]` attribute into a raw model with spans;
//! 2. [`validate`]: the raw model into a checked [`model::Chain`], collecting
//!    every error;
//! 3. [`symbolic`]: the product of exponentials and both Jacobians over a
//!    hash-consed expression graph (constant folding, structural zeros,
//!    shared subexpressions);
//! 4. [`emit`] and [`expand`]: the live part of the graph as straight-line Rust.
//!
//! A chain may also come from a file: `#[chain(urdf = "arm.urdf", base = "..",
//! tip = "..")]` ([`urdf`]) or `#[chain(file = "arm.toml")]` (the run-time
//! evaluator's schema, [`description`]). The file is read into a
//! [`description::Description`] and validated by
//! [`validate::validate_description`] with the rules and snapping of the
//! attribute syntax, then goes through the same stages 3 and 4.
//!
//! With the feature `builder` (on by default; the proc-macro does without),
//! [`Builder`] writes the generated code of a URDF or TOML file as a
//! formatted `.rs` file, from `build.rs`, and the `screwgen-expand` command
//! prints it:
//!
//! ```sh
//! cargo run -p screwgen-codegen --bin screwgen-expand -- robots/urdf/ur5.urdf --base base_link --tip tool0
//! ```

pub mod analytic_ik;
pub mod attr;
#[cfg(feature = "builder")]
mod builder;
mod ctxt;
pub mod description;
pub mod emit;
pub mod expand;
mod fallback;
pub mod model;
pub mod parse;
pub mod source;
pub mod symbolic;
pub mod urdf;
pub mod validate;

#[cfg(feature = "builder")]
pub use builder::{unparse, Builder, Error};
pub use model::ScalarType;

use std::path::Path;

use proc_macro2::TokenStream;
use syn::{Data, DeriveInput, Fields};

use crate::ctxt::Ctxt;
use crate::expand::Target;
use crate::validate::Field;

/// Expands `#[derive(Kinematics)]` on `input`. The paths of `urdf = ".."`
/// and `file = ".."` are relative to the crate's `CARGO_MANIFEST_DIR`.
pub fn derive_kinematics(input: &DeriveInput) -> TokenStream {
    derive_kinematics_in(input, &source::manifest_dir())
}

/// [`derive_kinematics`] for a crate whose manifest is in `manifest_dir` (the
/// directory the paths of `urdf = ".."` and `file = ".."` are relative to).
pub fn derive_kinematics_in(input: &DeriveInput, manifest_dir: &Path) -> TokenStream {
    match try_derive(input, manifest_dir) {
        Ok(tokens) => tokens,
        Err(errors) => {
            let target = Target {
                ident: &input.ident,
                generics: &input.generics,
            };
            let is_struct = matches!(input.data, Data::Struct(_));
            fallback::with_errors(input, manifest_dir, is_struct.then_some(&target), errors)
        }
    }
}

/// The expansion, or every error found.
///
/// # Errors
/// The compile errors of the input, each spanning the smallest wrong token.
pub fn try_derive(
    input: &DeriveInput,
    manifest_dir: &Path,
) -> Result<TokenStream, Vec<syn::Error>> {
    let ctxt = Ctxt::new();
    let target = Target {
        ident: &input.ident,
        generics: &input.generics,
    };
    let fields: Vec<Field> = match &input.data {
        Data::Struct(data) => match &data.fields {
            Fields::Named(named) => named
                .named
                .iter()
                .filter_map(|f| {
                    Some(Field {
                        ident: f.ident.as_ref()?,
                        ty: &f.ty,
                    })
                })
                .collect(),
            Fields::Unnamed(_) | Fields::Unit => Vec::new(),
        },
        Data::Enum(data) => {
            ctxt.error_spanned_by(
                data.enum_token,
                "#[derive(Kinematics)] works on structs, not enums: a robot is a struct whose fields are its parameters",
            );
            return Err(ctxt.into_errors());
        }
        Data::Union(data) => {
            ctxt.error_spanned_by(
                data.union_token,
                "#[derive(Kinematics)] works on structs, not unions: a robot is a struct whose fields are its parameters",
            );
            return Err(ctxt.into_errors());
        }
    };
    let raw = parse::parse_chain(&ctxt, &input.attrs);
    if raw.span.is_none() && !ctxt.has_errors() {
        ctxt.error_spanned_by(
            &input.ident,
            "#[derive(Kinematics)] needs a #[chain(...)] attribute listing the joints, base to tool, \
             e.g. #[chain(revolute(omega = [0, 0, 1], q = [0, 0, 0]))]",
        );
    }
    let is_tree = !raw.tree_frames.is_empty() || raw.frames.is_some();
    if let (true, Some(key)) = (is_tree, &raw.dynamics) {
        ctxt.error_spanned_by(
            key,
            "`dynamics` is generated for serial chains only (base to `tip`); \
             a tree's dynamics is not supported yet",
        );
    }
    if !raw.tree_frames.is_empty() && !raw.is_from_file() {
        let call_site = proc_macro2::Span::call_site();
        return match validate::validate_tree(&ctxt, &raw, &fields, call_site) {
            Some(tree) if !ctxt.has_errors() => {
                let tokens = expand::tree_impl(&target, &tree);
                Ok(quote::quote!(const _: () = { #tokens };))
            }
            _ => Err(ctxt.into_errors()),
        };
    }
    if raw.frames.is_some() || source::names_a_toml_tree(&raw, manifest_dir) {
        return match source::tree_from_attribute(&ctxt, &raw, manifest_dir) {
            Some((tree, path)) if !ctxt.has_errors() => {
                let tokens = expand::tree_impl(&target, &tree);
                let tracked = tracked_file(Some(path));
                Ok(quote::quote!(const _: () = { #tracked #tokens };))
            }
            _ => Err(ctxt.into_errors()),
        };
    }
    let (chain, tracked) = if raw.is_from_file() {
        match source::chain_from_attribute(&ctxt, &raw, manifest_dir) {
            Some((chain, path)) => (Some(chain), Some(path)),
            None => (None, None),
        }
    } else {
        let call_site = proc_macro2::Span::call_site();
        (validate::validate(&ctxt, &raw, &fields, call_site), None)
    };
    if let Some(chain) = &chain {
        validate::dynamics::check_has_mass(&ctxt, &raw, chain);
    }
    match chain {
        Some(chain) if !ctxt.has_errors() => {
            let mut tokens = expand::chain_impl(&target, &chain);
            if raw.dynamics.is_some() {
                tokens.extend(expand::dynamics_impl(&target, &chain));
            }
            if let Some(request) = &raw.analytic_ik {
                match analytic_ik::expand(&target, &chain, request) {
                    Ok(ik) => tokens.extend(ik),
                    Err(error) => return Err(vec![error]),
                }
            }
            let tracked = tracked_file(tracked);
            Ok(quote::quote!(const _: () = { #tracked #tokens };))
        }
        _ => Err(ctxt.into_errors()),
    }
}

/// `include_bytes!` of the description file: Cargo rebuilds a crate when a
/// file it includes changes, so editing the file regenerates the code.
fn tracked_file(path: Option<std::path::PathBuf>) -> Option<TokenStream> {
    path.and_then(|path| std::path::absolute(path).ok())
        .and_then(|path| path.to_str().map(str::to_string))
        .map(|path| {
            quote::quote!(
                const _: &[u8] = ::core::include_bytes!(#path);
            )
        })
}
