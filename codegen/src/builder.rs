//! The generator from `build.rs`, as prost-build and bindgen are used: a
//! URDF or TOML file in, a formatted `.rs` file out.

use std::fmt;
use std::path::{Path, PathBuf};

use proc_macro2::TokenStream;
use quote::quote;

use crate::expand::{self, Target};
use crate::model::{Chain, ScalarType};
use crate::source::{self, Format};
use crate::validate::{self, Settings};

/// Generates the kinematics of a chain described by a file, as Rust source:
/// a unit struct and the same `impl Chain<N>` (plus `JOINT_NAMES`, `DOF`,
/// `to_poe_chain`) that `#[derive(Kinematics)]` writes.
///
/// Paths are used as given: in a build script, Cargo runs it in the
/// package's directory, so a relative path is relative to the package (as in
/// the attribute). The file is converted, checked and snapped exactly as
/// `#[chain(urdf = "..")]` and `#[chain(file = "..")]` do.
///
/// # Example
///
/// In `build.rs` (with `screwgen-codegen` as a build-dependency):
///
/// ```no_run
/// use std::path::PathBuf;
///
/// fn main() -> Result<(), screwgen_codegen::Error> {
///     let out_dir = PathBuf::from(std::env::var("OUT_DIR").unwrap());
///     screwgen_codegen::Builder::from_urdf("urdf/ur5.urdf", "base_link", "tool0")
///         .struct_name("Ur5")
///         .write_to(out_dir.join("ur5.rs"))
/// }
/// ```
///
/// and in the crate (which depends on `screwgen`):
///
/// ```ignore
/// include!(concat!(env!("OUT_DIR"), "/ur5.rs"));
///
/// use screwgen::Chain;
/// let pose = Ur5.forward_kinematics(&[0.0; 6]);
/// ```
///
/// The source itself, from the catalog's UR5 URDF:
///
/// ```
/// let code = screwgen_codegen::Builder::from_urdf("urdf/ur5.urdf", "base_link", "tool0")
///     .struct_name("Ur5")
///     .generate()?;
/// assert!(code.contains("pub struct Ur5;"));
/// assert!(code.contains("fn forward_kinematics"));
/// # Ok::<(), screwgen_codegen::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct Builder {
    path: PathBuf,
    format: Format,
    struct_name: Option<String>,
    settings: Settings,
    doc: Option<String>,
    rerun_if_changed: bool,
}

/// Why generation failed: a message per problem, each naming the file (and
/// the line, where there is one).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Error {
    messages: Vec<String>,
}

impl Error {
    fn new(message: impl Into<String>) -> Self {
        Error {
            messages: vec![message.into()],
        }
    }

    /// Every problem, one message each.
    pub fn messages(&self) -> &[String] {
        &self.messages
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.messages.join("\n"))
    }
}

impl std::error::Error for Error {}

impl Builder {
    fn new(path: &Path, format: Format) -> Self {
        Builder {
            path: path.to_path_buf(),
            format,
            struct_name: None,
            settings: Settings::default(),
            doc: None,
            // Cargo sets `CARGO_CFG_*` for build scripts only.
            rerun_if_changed: std::env::var_os("CARGO_CFG_TARGET_ARCH").is_some(),
        }
    }

    /// The serial chain of the URDF at `path` from link `base` (the base
    /// frame) to link `tip` (the tool frame).
    pub fn from_urdf(path: impl AsRef<Path>, base: &str, tip: &str) -> Self {
        Builder::new(
            path.as_ref(),
            Format::Urdf {
                base: base.to_string(),
                tip: tip.to_string(),
            },
        )
    }

    /// The chain in the TOML file at `path`, in the run-time evaluator's
    /// schema.
    pub fn from_toml(path: impl AsRef<Path>) -> Self {
        Builder::new(path.as_ref(), Format::Toml)
    }

    /// The generated struct's name; by default the file's name in
    /// UpperCamelCase (`cobra_s600.urdf` gives `CobraS600`).
    pub fn struct_name(mut self, name: impl Into<String>) -> Self {
        self.struct_name = Some(name.into());
        self
    }

    /// The scalar type of the generated code (default `f64`).
    pub fn scalar(mut self, scalar: ScalarType) -> Self {
        self.settings.scalar = scalar;
        self
    }

    /// The snapping threshold (default `1e-9`, `0` turns snapping off; see
    /// [`validate::snap_unit_vector`]).
    pub fn snap(mut self, snap: f64) -> Self {
        self.settings.snap = snap;
        self
    }

    /// Whether axes whose norm is within 1e-3 of 1 are divided by it instead
    /// of refused (default `false`: an axis must be a unit vector to 1e-9);
    /// the attribute's `normalize_axes`. For files written with a few
    /// significant digits, such as a URDF axis `0.7071 0.7071 0`.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen_codegen::Builder;
    ///
    /// let dir = std::env::temp_dir().join("screwgen-normalize-axes-doc");
    /// std::fs::create_dir_all(&dir).unwrap();
    /// let file = dir.join("diagonal.toml");
    /// std::fs::write(
    ///     &file,
    ///     "[[joints]]\ntype = \"revolute\"\nomega = [0.7071, 0.7071, 0]\nq = [0, 0, 0]\n",
    /// )
    /// .unwrap();
    /// let strict = Builder::from_toml(&file).chain().unwrap_err();
    /// assert!(strict.messages()[0].contains("add `normalize_axes`"));
    /// assert!(Builder::from_toml(&file).normalize_axes(true).chain().is_ok());
    /// ```
    pub fn normalize_axes(mut self, normalize: bool) -> Self {
        self.settings.normalize_axes = normalize;
        self
    }

    /// The struct's doc comment (by default, which file and links it was
    /// generated from).
    pub fn doc(mut self, doc: impl Into<String>) -> Self {
        self.doc = Some(doc.into());
        self
    }

    /// Whether [`Builder::write_to`] prints `cargo:rerun-if-changed=<file>`,
    /// so that Cargo reruns the build script when the file changes. By
    /// default it does when run by a build script.
    pub fn emit_rerun_if_changed(mut self, emit: bool) -> Self {
        self.rerun_if_changed = emit;
        self
    }

    fn name(&self) -> Result<syn::Ident, Error> {
        let name = match &self.struct_name {
            Some(name) => name.clone(),
            None => upper_camel_case(
                &self
                    .path
                    .file_stem()
                    .map(|stem| stem.to_string_lossy().into_owned())
                    .unwrap_or_default(),
            ),
        };
        syn::parse_str::<syn::Ident>(&name)
            .map_err(|_| Error::new(format!("struct name `{name}` is not a Rust identifier")))
    }

    /// The validated chain.
    ///
    /// # Errors
    /// The file cannot be read, or describes no valid chain.
    pub fn chain(&self) -> Result<Chain, Error> {
        validate::check_snap_value(self.settings.snap).map_err(Error::new)?;
        let file = source::read(&self.path, Path::new(".")).map_err(Error::new)?;
        let written = self.path.display().to_string();
        source::chain_from_text(&file.text, &self.format, self.settings).map_err(|diagnostics| {
            Error {
                messages: diagnostics.iter().map(|d| d.render(&written)).collect(),
            }
        })
    }

    /// The generated items as tokens: the struct, and its impls inside
    /// `const _: () = { .. };`.
    ///
    /// # Errors
    /// As [`Builder::chain`], or a struct name that is not an identifier.
    pub fn tokens(&self) -> Result<TokenStream, Error> {
        let ident = self.name()?;
        let chain = self.chain()?;
        let generics = syn::Generics::default();
        let body = expand::chain_impl(
            &Target {
                ident: &ident,
                generics: &generics,
            },
            &chain,
        );
        let mut items: syn::File = syn::parse2(body).map_err(|error| {
            Error::new(format!(
                "internal error: the generated code does not parse: {error}"
            ))
        })?;
        for item in &mut items.items {
            if let syn::Item::Impl(inherent) = item {
                if inherent.trait_.is_none() {
                    // Outside a derive, rustc warns on items the including crate
                    // does not use, and clippy on `to_poe_chain(&self)` of a
                    // `Copy` type.
                    inherent.attrs.push(syn::parse_quote!(
                        #[allow(dead_code, clippy::wrong_self_convention)]
                    ));
                }
            }
        }
        let body = &items.items;
        let doc = self.doc.clone().unwrap_or_else(|| self.default_doc());
        let doc = doc.lines().map(|line| format!(" {line}"));
        Ok(quote! {
            #(#[doc = #doc])*
            #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
            pub struct #ident;

            const _: () = { #(#body)* };
        })
    }

    fn default_doc(&self) -> String {
        let file = self.path.display();
        match &self.format {
            Format::Urdf { base, tip } => format!(
                "The serial chain of `{file}` from link `{base}` to link `{tip}`.\n\n\
                 Generated by screwgen-codegen."
            ),
            Format::Toml => format!("The chain of `{file}`.\n\nGenerated by screwgen-codegen."),
        }
    }

    /// The generated Rust source, formatted (prettyplease), with a header
    /// saying where it comes from.
    ///
    /// # Errors
    /// As [`Builder::tokens`].
    pub fn generate(&self) -> Result<String, Error> {
        let tokens = self.tokens()?;
        let file: syn::File = syn::parse2(tokens).map_err(|error| {
            Error::new(format!(
                "internal error: the generated code does not parse: {error}"
            ))
        })?;
        let source = match &self.format {
            Format::Urdf { base, tip } => {
                format!("{} ({base} → {tip})", self.path.display())
            }
            Format::Toml => self.path.display().to_string(),
        };
        Ok(format!(
            "// @generated by screwgen-codegen from {source}; do not edit.\n\n{}",
            unparse(&file)
        ))
    }

    /// Writes [`Builder::generate`]'s source to `path` (unless the file
    /// already holds exactly it, so that Cargo does not rebuild for nothing),
    /// and prints `cargo:rerun-if-changed` for the description file (see
    /// [`Builder::emit_rerun_if_changed`]).
    ///
    /// # Errors
    /// As [`Builder::generate`], or `path` cannot be written.
    pub fn write_to(&self, path: impl AsRef<Path>) -> Result<(), Error> {
        if self.rerun_if_changed {
            println!("cargo:rerun-if-changed={}", self.path.display());
        }
        let path = path.as_ref();
        let source = self.generate()?;
        if std::fs::read_to_string(path).is_ok_and(|existing| existing == source) {
            return Ok(());
        }
        std::fs::write(path, source)
            .map_err(|error| Error::new(format!("cannot write `{}`: {error}", path.display())))
    }
}

/// `cobra_s600` → `CobraS600`.
fn upper_camel_case(name: &str) -> String {
    name.split(|c: char| !c.is_alphanumeric())
        .filter(|word| !word.is_empty())
        .map(|word| {
            let mut chars = word.chars();
            chars.next().map_or_else(String::new, |first| {
                first.to_uppercase().chain(chars).collect()
            })
        })
        .collect()
}

/// The generated code of `file`, formatted by prettyplease, with the lane
/// impl inside `sg::simd_lanes! { .. }` formatted as the items it holds
/// (prettyplease prints the tokens of a macro as they come).
pub fn unparse(file: &syn::File) -> String {
    let mut file = file.clone();
    let mut gated = Vec::new();
    for item in &mut file.items {
        match item {
            syn::Item::Macro(item) => take_gated(&mut item.mac, &mut gated),
            syn::Item::Const(item) => {
                if let syn::Expr::Block(block) = &mut *item.expr {
                    for stmt in &mut block.block.stmts {
                        match stmt {
                            syn::Stmt::Macro(stmt) => take_gated(&mut stmt.mac, &mut gated),
                            syn::Stmt::Item(syn::Item::Macro(item)) => {
                                take_gated(&mut item.mac, &mut gated);
                            }
                            _ => {}
                        }
                    }
                }
            }
            _ => {}
        }
    }
    let mut text = prettyplease::unparse(&file);
    let empty = format!("{GATE}! {{}}");
    for tokens in gated {
        let items = syn::parse2::<syn::File>(tokens)
            .map(|items| prettyplease::unparse(&items))
            .expect("the gated items are items");
        let at = text.find(&empty).expect("the emptied gate is in the text");
        let indent = text[..at].rfind('\n').map_or(0, |newline| at - newline - 1);
        let indent = " ".repeat(indent);
        let body: String = items
            .lines()
            .map(|line| match line {
                "" => "\n".to_string(),
                _ => format!("{indent}    {line}\n"),
            })
            .collect();
        text.replace_range(
            at..at + empty.len(),
            &format!("{GATE}! {{\n{body}{indent}}}"),
        );
    }
    text
}

/// The path of the runtime's `simd` gate, as the generated code writes it.
const GATE: &str = "sg::simd_lanes";

/// Moves the tokens of `mac` to `gated` if it is the `simd` gate.
fn take_gated(mac: &mut syn::Macro, gated: &mut Vec<TokenStream>) {
    if mac
        .path
        .segments
        .last()
        .is_some_and(|last| last.ident == "simd_lanes")
    {
        gated.push(std::mem::take(&mut mac.tokens));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_structs_after_their_files() {
        assert_eq!(upper_camel_case("cobra_s600"), "CobraS600");
        assert_eq!(upper_camel_case("lbr-iiwa.14"), "LbrIiwa14");
        let builder = Builder::from_toml("robots/ur5.toml");
        assert_eq!(builder.name().unwrap(), "Ur5");
        let error = Builder::from_toml("robots/5axis.toml").name().unwrap_err();
        assert_eq!(
            error.to_string(),
            "struct name `5axis` is not a Rust identifier"
        );
    }

    #[test]
    fn reports_an_out_of_range_snap() {
        let error = Builder::from_toml("x.toml").snap(0.1).chain().unwrap_err();
        assert_eq!(
            error.to_string(),
            "snap must be between 0 and 1e-3, found 1e-1"
        );
    }
}
