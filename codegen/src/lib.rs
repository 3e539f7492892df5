//! The screwgen code generator as a library.
//!
//! `#[derive(Kinematics)]` (crate `screwgen-macros`) is a thin wrapper around
//! [`derive_kinematics`]. The pipeline has four stages, each a pure function
//! of the one before (the modules form no cycle; `tests/modules.rs` keeps it
//! so):
//!
//! 1. `parse`: the `#[chain(...)]` attribute into a raw model with spans;
//! 2. `validate`: the raw model into a checked `model::Chain`, collecting
//!    every error;
//! 3. `symbolic`: the product of exponentials and both Jacobians over a
//!    hash-consed expression graph (constant folding, structural zeros,
//!    shared subexpressions);
//! 4. `emit` and `expand`: the live part of the graph as straight-line Rust
//!    (`analytic_ik`: the closed-form inverse kinematics).
//!
//! A chain may also come from a file: `#[chain(urdf = "arm.urdf", base = "..",
//! tip = "..")]` (`urdf`) or `#[chain(file = "arm.toml")]` (the run-time
//! evaluator's schema, `description`), read once by `source` into a
//! `description::Description` and validated with the rules and snapping of
//! the attribute syntax, then through the same stages 3 and 4. On error,
//! `fallback` writes stub items next to the errors from what the stages
//! learned of the chain's shape ([`Failure`]).
//!
//! With the feature `builder` (on by default; the proc-macro does without),
//! [`Builder`] writes the generated code of a URDF or TOML file as a
//! formatted `.rs` file, from `build.rs`, and the `screwgen-expand` command
//! prints it:
//!
//! ```sh
//! cargo run -p screwgen-codegen --bin screwgen-expand -- robots/urdf/ur5.urdf --base base_link --tip tool0
//! ```

mod analytic_ik;
mod attr;
#[cfg(feature = "builder")]
mod builder;
mod ctxt;
mod description;
mod emit;
mod expand;
mod fallback;
mod model;
mod parse;
mod source;
mod symbolic;
mod urdf;
mod validate;

#[cfg(feature = "builder")]
pub use builder::{unparse, Builder, Error};
pub use model::ScalarType;

/// What codegen's stage tests (`codegen/tests`), the fuzz targets and the
/// `screwgen-expand` command reach inside the generator, module by module.
/// Not an API: no stability, no docs; users call [`derive_kinematics`],
/// [`try_derive`] and [`Builder`].
#[doc(hidden)]
pub mod __private {
    pub mod description {
        pub use crate::description::{
            from_toml, tree_from_toml, Diagnostic, MotionDescription, TomlFile,
        };
    }
    pub mod expand {
        pub use crate::expand::{chain_impl, Target};
    }
    pub mod model {
        pub use crate::model::{
            Body, Chain, Coupling, HomePose, Joint, Motion, Parameter, ScalarType, Term,
        };
    }
    pub mod source {
        pub use crate::source::{chain_from_text, tree_from_text, Format};
    }
    pub mod symbolic {
        pub use crate::symbolic::{
            BodyJacobianRoute, Graph, Kinematics, NodeId, PoseRoute, MAX_HESSIAN_JOINTS,
        };
    }
    pub mod urdf {
        pub use crate::urdf::{from_urdf, from_urdf_tree, links, links_hint};
    }
    pub mod validate {
        pub use crate::validate::{validate_tree_description, Settings};
    }
}

use std::path::Path;

use proc_macro2::TokenStream;
use syn::{Data, DeriveInput, Fields};

use crate::ctxt::Ctxt;
use crate::description::TomlFile;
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
        Err(failure) => {
            let target = Target {
                ident: &input.ident,
                generics: &input.generics,
            };
            fallback::with_errors(&target, failure.errors, failure.shape.as_ref())
        }
    }
}

/// Why a derive failed: every error found, each spanning the smallest wrong
/// token, and what was learned of the chain's shape on the way (for the
/// stub items [`derive_kinematics`] emits next to the errors).
pub struct Failure {
    /// The compile errors.
    pub errors: Vec<syn::Error>,
    shape: Option<fallback::Shape>,
}

impl std::fmt::Debug for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Failure")
            .field("errors", &self.errors)
            .finish_non_exhaustive()
    }
}

impl Failure {
    fn new(ctxt: Ctxt, shape: Option<fallback::Shape>) -> Self {
        Self {
            errors: ctxt.into_errors(),
            shape,
        }
    }
}

/// The expansion, or every error found.
///
/// # Errors
/// The compile errors of the input, each spanning the smallest wrong token.
///
/// # Example
///
/// ```
/// let input: syn::DeriveInput = syn::parse_quote! {
///     #[chain(revolute(omega = [0, 0, 2], q = [0, 0, 0]))]
///     struct Arm;
/// };
/// let failure = screwgen_codegen::try_derive(&input, std::path::Path::new(".")).unwrap_err();
/// assert_eq!(failure.errors.len(), 1);
/// assert!(failure.errors[0].to_string().contains("unit"));
/// ```
pub fn try_derive(input: &DeriveInput, manifest_dir: &Path) -> Result<TokenStream, Failure> {
    let ctxt = Ctxt::new();
    let target = Target {
        ident: &input.ident,
        generics: &input.generics,
    };
    let Some(fields) = struct_fields(&ctxt, input) else {
        return Err(Failure::new(ctxt, None));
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
    if is_tree {
        no_analytic_ik_on_trees(&ctxt, &raw);
    }
    // The scalar for the stub items, on a scratch context (validation
    // reports the errors of the settings).
    let scalar = validate::settings(&Ctxt::new(), &raw).scalar;
    if !raw.tree_frames.is_empty() && !raw.is_from_file() {
        let call_site = proc_macro2::Span::call_site();
        let tree = validate::validate_tree(&ctxt, &raw, &fields, call_site);
        if let Some(tree) = &tree {
            validate::dynamics::check_tree_has_mass(&ctxt, &raw, tree);
        }
        return match tree {
            Some(tree) if !ctxt.has_errors() => {
                let tokens = tree_tokens(&target, &raw, &tree);
                Ok(quote::quote!(const _: () = { #tokens };))
            }
            _ => {
                let shape = fallback::TreeShape::of_attribute(&raw, scalar);
                Err(Failure::new(ctxt, Some(fallback::Shape::Tree(shape))))
            }
        };
    }
    // `file = ".."`, read and parsed once, for the tree and chain readers.
    let toml_file = source::read_toml(&raw, manifest_dir);
    let toml = toml_file.as_ref().map(|read| match read {
        Ok(file) => Ok((file.path.as_path(), TomlFile::parse(&file.text))),
        Err(message) => Err(message.as_str()),
    });
    let toml_tree = matches!(&toml, Some(Ok((_, file))) if file.is_tree());
    if toml_tree && !is_tree {
        no_analytic_ik_on_trees(&ctxt, &raw);
    }
    if raw.frames.is_some() || toml_tree {
        return derive_tree_from_file(&target, ctxt, &raw, manifest_dir, toml, scalar);
    }
    derive_chain(&target, ctxt, &raw, &fields, manifest_dir, toml, scalar)
}

/// The struct's named fields (none for a tuple or unit struct), or `None`
/// with the error for an enum or a union.
fn struct_fields<'a>(ctxt: &Ctxt, input: &'a DeriveInput) -> Option<Vec<Field<'a>>> {
    use quote::ToTokens;
    let (token, kind) = match &input.data {
        Data::Struct(data) => {
            return Some(match &data.fields {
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
            });
        }
        Data::Enum(data) => (data.enum_token.to_token_stream(), "enums"),
        Data::Union(data) => (data.union_token.to_token_stream(), "unions"),
    };
    ctxt.error_spanned_by(
        token,
        format!(
            "#[derive(Kinematics)] works on structs, not {kind}: a robot is a struct whose \
             fields are its parameters"
        ),
    );
    None
}

/// `analytic_ik` on a tree: an error at the key (else only a call of the
/// missing `analytic_ik` method would fail, far from the cause).
fn no_analytic_ik_on_trees(ctxt: &Ctxt, raw: &parse::RawChain) {
    if let Some(request) = &raw.analytic_ik {
        ctxt.error_spanned_by(
            &request.key,
            "`analytic_ik` is generated for serial chains only (base to `tip`); a tree \
             (`frames`) has no closed-form inverse kinematics: derive the chain to one \
             frame's link with `tip = \"..\"` for it",
        );
    }
}

/// The expansion of a tree read from a file (`urdf = "..", frames = [..]`
/// or a TOML tree).
fn derive_tree_from_file(
    target: &Target,
    ctxt: Ctxt,
    raw: &parse::RawChain,
    manifest_dir: &Path,
    toml: Option<source::TomlRead>,
    scalar: ScalarType,
) -> Result<TokenStream, Failure> {
    let is_toml = toml.is_some();
    let mut file = source::FileTree::default();
    let read = source::tree_from_attribute(&ctxt, raw, manifest_dir, toml, &mut file);
    if let Some((tree, _)) = &read {
        validate::dynamics::check_tree_has_mass(&ctxt, raw, tree);
    }
    match read {
        Some((tree, path)) if !ctxt.has_errors() => {
            let tokens = tree_tokens(target, raw, &tree);
            let tracked = tracked_file(Some(path));
            Ok(quote::quote!(const _: () = { #tracked #tokens };))
        }
        _ => {
            let frames = if is_toml {
                file.frames
            } else {
                fallback::TreeShape::attribute_frames(raw)
            };
            let shape = fallback::TreeShape {
                scalar,
                frames,
                joints: file.joints,
                dynamics: raw.dynamics.is_some(),
            };
            Err(Failure::new(ctxt, Some(fallback::Shape::Tree(shape))))
        }
    }
}

/// A tree's items, and its dynamics if `dynamics` asks for them.
fn tree_tokens(target: &Target, raw: &parse::RawChain, tree: &model::Tree) -> TokenStream {
    let mut tokens = expand::tree_impl(target, tree);
    if raw.dynamics.is_some() {
        tokens.extend(expand::tree_dynamics_impl(target, tree));
    }
    tokens
}

/// The expansion of a serial chain, written in the attribute or read from
/// a file, with its `impl AnalyticIk` if asked for.
fn derive_chain(
    target: &Target,
    ctxt: Ctxt,
    raw: &parse::RawChain,
    fields: &[Field],
    manifest_dir: &Path,
    toml: Option<source::TomlRead>,
    scalar: ScalarType,
) -> Result<TokenStream, Failure> {
    let mut shape = fallback::ChainShape::of_attribute(raw, scalar);
    let (chain, tracked) = if raw.is_from_file() {
        let mut joints = None;
        let read = source::chain_from_attribute(&ctxt, raw, manifest_dir, toml, &mut joints);
        shape.dof = joints;
        match read {
            Some((chain, path)) => (Some(chain), Some(path)),
            None => (None, None),
        }
    } else {
        let call_site = proc_macro2::Span::call_site();
        (validate::validate(&ctxt, raw, fields, call_site), None)
    };
    if let Some(chain) = &chain {
        validate::dynamics::check_has_mass(&ctxt, raw, chain);
    }
    match chain {
        Some(chain) if !ctxt.has_errors() => {
            let mut tokens = expand::chain_impl(target, &chain);
            if raw.dynamics.is_some() {
                tokens.extend(expand::dynamics_impl(target, &chain));
                tokens.extend(expand::regressor_impl(target, &chain));
            }
            if let Some(request) = &raw.analytic_ik {
                match analytic_ik::expand(target, &chain, request) {
                    Ok(ik) => tokens.extend(ik),
                    Err(error) => {
                        ctxt.syn_error(error);
                        return Err(Failure::new(ctxt, Some(fallback::Shape::Chain(shape))));
                    }
                }
            }
            let tracked = tracked_file(tracked);
            Ok(quote::quote!(const _: () = { #tracked #tokens };))
        }
        _ => Err(Failure::new(ctxt, Some(fallback::Shape::Chain(shape)))),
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
