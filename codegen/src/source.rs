//! Chains described by a file: finding and reading the file, converting it
//! ([`crate::urdf`], [`crate::description`]), validating the result, and
//! messages that name the file.

use std::path::{Path, PathBuf};

use crate::ctxt::Ctxt;
use crate::description::{self, Diagnostic, Subject, TomlFile, TreeDescription};
use crate::model::{Chain, Tree};
use crate::parse::RawChain;
use crate::urdf;
use crate::validate::{self, FileSource, Settings};

/// What kind of description a file holds.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Format {
    /// A URDF, and the links its serial chain runs between.
    Urdf {
        /// The link the chain starts at (the base frame).
        base: String,
        /// The link the chain ends at (the tool frame).
        tip: String,
    },
    /// The chain schema (`description`) as TOML.
    Toml,
}

/// A description file read into memory.
#[derive(Clone, Debug)]
pub struct SourceFile {
    /// Where it was read from.
    pub path: PathBuf,
    /// Its text.
    pub text: String,
}

/// Reads `path`, relative to `base_dir` unless absolute.
///
/// # Errors
/// A message naming the resolved path and why it cannot be read.
pub fn read(path: &Path, base_dir: &Path) -> Result<SourceFile, String> {
    let resolved = base_dir.join(path);
    match screwgen_urdf::read_file(&resolved) {
        Ok(text) => Ok(SourceFile {
            path: resolved,
            text,
        }),
        Err(why) => Err(format!("cannot read `{}`: {why}", resolved.display())),
    }
}

/// The chain described by `text` in `format`, checked and snapped with
/// `settings`.
///
/// # Errors
/// Every problem found; [`Diagnostic::render`] names the file and the line.
pub fn chain_from_text(
    text: &str,
    format: &Format,
    settings: Settings,
) -> Result<Chain, Vec<Diagnostic>> {
    let description = match format {
        Format::Urdf { base, tip } => urdf::from_urdf(text, base, tip)?,
        Format::Toml => description::from_toml(text)?,
    };
    validate::validate_description(&description, settings)
}

/// The tree of the URDF `text` from link `base` to the links `frames`,
/// checked and snapped with `settings`.
///
/// # Errors
/// Every problem found; [`Diagnostic::render`] names the file and the line.
pub fn tree_from_text(
    text: &str,
    base: &str,
    frames: &[&str],
    settings: Settings,
) -> Result<Tree, Vec<Diagnostic>> {
    let description = urdf::from_urdf_tree(text, base, frames)?;
    validate::validate_tree_description(&description, settings)
}

/// A TOML file an attribute names, read and parsed once: where it was read
/// from and its document, or why it cannot be read.
pub(crate) type TomlRead<'a> = Result<(&'a Path, TomlFile<'a>), &'a str>;

/// The file an attribute's `file = ".."` names, read once (`None` when
/// there is no `file` or it is not a string, which validation reports).
pub(crate) fn read_toml(raw: &RawChain, manifest_dir: &Path) -> Option<Result<SourceFile, String>> {
    let Some(file) = &raw.file else {
        return None;
    };
    let syn::Expr::Lit(syn::ExprLit {
        lit: syn::Lit::Str(path),
        ..
    }) = &file.value
    else {
        return None;
    };
    Some(read(Path::new(&path.value()), manifest_dir))
}

/// What the file of a tree says of it as far as it reads: the frames'
/// names of a TOML tree and the joint counts (independent, all).
#[derive(Default)]
pub(crate) struct FileTree {
    pub frames: Option<Vec<String>>,
    pub joints: Option<(usize, usize)>,
}

/// The tree an attribute's `urdf = "..", base = "..", frames = [..]` or
/// `file = ".."` (a TOML tree, `toml` as read) describes, and the file it
/// was read from. Errors point at the attribute's value tokens: the path for
/// the file's problems, `base` or the `frames` entry for a link that is not
/// there. What the file says of the tree is recorded in `shape` on the way,
/// for the stub items of a failure.
pub(crate) fn tree_from_attribute(
    ctxt: &Ctxt,
    raw: &RawChain,
    manifest_dir: &Path,
    toml: Option<TomlRead>,
    shape: &mut FileTree,
) -> Option<(Tree, PathBuf)> {
    let settings = validate::settings(ctxt, raw);
    let (path, base, frames) = match validate::check_file_source(ctxt, raw)? {
        FileSource::Urdf {
            path,
            base,
            frames: Some(frames),
            ..
        } => (path, base, frames),
        FileSource::Urdf { .. } => return None,
        FileSource::Toml { path } => {
            return toml_tree_from_attribute(ctxt, path, toml?, settings, shape)
        }
    };
    let written = path.value();
    let file = read_or_report(ctxt, path, manifest_dir)?;
    let Some(base) = base else {
        let links = urdf::links_hint(&file.text);
        ctxt.error_spanned_by(
            path,
            format!("`urdf` needs `base = \"...\"`, the link the tree starts at{links}"),
        );
        return None;
    };
    let names: Vec<String> = frames.iter().map(|f| f.value()).collect();
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    let description = urdf::from_urdf_tree(&file.text, &base.value(), &names);
    shape.joints = description.as_ref().ok().map(TreeDescription::joint_counts);
    match description
        .and_then(|description| validate::validate_tree_description(&description, settings))
    {
        Ok(tree) => (!ctxt.has_errors()).then_some((tree, file.path)),
        Err(diagnostics) => {
            for diagnostic in diagnostics {
                match diagnostic.subject {
                    Subject::Base => ctxt.error_spanned_by(base, diagnostic.message),
                    Subject::Frame(i) if i < frames.len() => {
                        ctxt.error_spanned_by(frames[i], diagnostic.message);
                    }
                    _ => ctxt.error_spanned_by(path, diagnostic.render(&written)),
                }
            }
            None
        }
    }
}

/// The tree of a TOML file in the run-time tree schema.
fn toml_tree_from_attribute(
    ctxt: &Ctxt,
    path: &syn::LitStr,
    toml: TomlRead,
    settings: Settings,
    shape: &mut FileTree,
) -> Option<(Tree, PathBuf)> {
    let written = path.value();
    let (file_path, file) = toml_or_report(ctxt, path, toml)?;
    shape.frames = file.frame_names();
    let description = file.tree();
    shape.joints = description.as_ref().ok().map(TreeDescription::joint_counts);
    let tree = description
        .and_then(|description| validate::validate_tree_description(&description, settings));
    match tree {
        Ok(tree) => (!ctxt.has_errors()).then_some((tree, file_path.to_path_buf())),
        Err(diagnostics) => {
            for diagnostic in diagnostics {
                ctxt.error_spanned_by(path, diagnostic.render(&written));
            }
            None
        }
    }
}

/// The TOML file as read, or `None` with the reason it cannot be read
/// reported at `path`.
fn toml_or_report<'a>(
    ctxt: &Ctxt,
    path: &syn::LitStr,
    toml: TomlRead<'a>,
) -> Option<(&'a Path, TomlFile<'a>)> {
    toml.map_err(|message| ctxt.error_spanned_by(path, message))
        .ok()
}

/// The file `path` names, or `None` with the reason reported at `path`.
fn read_or_report(ctxt: &Ctxt, path: &syn::LitStr, manifest_dir: &Path) -> Option<SourceFile> {
    match read(Path::new(&path.value()), manifest_dir) {
        Ok(file) => Some(file),
        Err(message) => {
            ctxt.error_spanned_by(path, message);
            None
        }
    }
}

/// The directory the paths of `urdf = ".."` and `file = ".."` are relative
/// to: the crate's `CARGO_MANIFEST_DIR` (the current directory outside Cargo).
pub fn manifest_dir() -> PathBuf {
    std::env::var_os("CARGO_MANIFEST_DIR").map_or_else(|| PathBuf::from("."), PathBuf::from)
}

/// The chain an attribute's `urdf = ".."` or `file = ".."` (`toml` as
/// read) describes, and the file it was read from (for the expansion to
/// track). Errors point at the attribute's value tokens: the path for the
/// file's problems, `base` or `tip` for a link that is not there. `joints`
/// is set to the number of the file's joints once its description reads,
/// for the stub items of a failure.
pub(crate) fn chain_from_attribute(
    ctxt: &Ctxt,
    raw: &RawChain,
    manifest_dir: &Path,
    toml: Option<TomlRead>,
    joints: &mut Option<usize>,
) -> Option<(Chain, PathBuf)> {
    let settings = validate::settings(ctxt, raw);
    let source = validate::check_file_source(ctxt, raw)?;
    let (path, base, tip) = match source {
        FileSource::Urdf {
            path, base, tip, ..
        } => (path, base, tip),
        FileSource::Toml { path } => (path, None, None),
    };
    let written = path.value();
    let (description, file_path) = match source {
        FileSource::Toml { .. } => {
            let (file_path, file) = toml_or_report(ctxt, path, toml?)?;
            (file.chain(), file_path.to_path_buf())
        }
        FileSource::Urdf { .. } => {
            let file = read_or_report(ctxt, path, manifest_dir)?;
            let (Some(base), Some(tip)) = (base, tip) else {
                let links = urdf::links_hint(&file.text);
                for (key, given, what) in [("base", base, "starts at"), ("tip", tip, "ends at")] {
                    if given.is_none() {
                        ctxt.error_spanned_by(
                            path,
                            format!(
                                "`urdf` needs `{key} = \"...\"`, the link the chain {what}{links}"
                            ),
                        );
                    }
                }
                return None;
            };
            let description = urdf::from_urdf(&file.text, &base.value(), &tip.value());
            (description, file.path)
        }
    };
    *joints = description
        .as_ref()
        .ok()
        .map(|description| description.joints.len());
    match description.and_then(|description| validate::validate_description(&description, settings))
    {
        Ok(chain) => (!ctxt.has_errors()).then_some((chain, file_path)),
        Err(diagnostics) => {
            for diagnostic in diagnostics {
                match (diagnostic.subject, base, tip) {
                    (Subject::Base, Some(base), _) => {
                        ctxt.error_spanned_by(base, diagnostic.message);
                    }
                    (Subject::Tip, _, Some(tip)) => ctxt.error_spanned_by(tip, diagnostic.message),
                    _ => ctxt.error_spanned_by(path, diagnostic.render(&written)),
                }
            }
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_missing_file_names_the_resolved_path() {
        let message = read(Path::new("urdf/nowhere.urdf"), Path::new("/some/crate")).unwrap_err();
        assert_eq!(
            message,
            "cannot read `/some/crate/urdf/nowhere.urdf`: no such file"
        );
        // An absolute path is taken as it is.
        let message = read(Path::new("/nowhere.toml"), Path::new("/some/crate")).unwrap_err();
        assert_eq!(message, "cannot read `/nowhere.toml`: no such file");
    }
}
