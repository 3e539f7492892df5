//! `screwgen-expand`: prints the code screwgen generates, formatted, so that
//! it can be read and reviewed.
//!
//! ```sh
//! # A catalog robot: every #[derive(Kinematics)] struct of a Rust file.
//! cargo run -p screwgen-codegen --bin screwgen-expand -- robots/src/ur5.rs
//! # A URDF, between two links.
//! cargo run -p screwgen-codegen --bin screwgen-expand -- robots/urdf/ur5.urdf --base base_link --tip tool0
//! # A TOML chain in the run-time evaluator's schema.
//! cargo run -p screwgen-codegen --bin screwgen-expand -- robots/ur5.toml --scalar f32
//! ```

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use quote::ToTokens;
use screwgen_codegen::{Builder, ScalarType};

const USAGE: &str = "\
screwgen-expand: print the code screwgen generates, formatted

usage:
    screwgen-expand <FILE.rs>
        the expansion of every #[derive(Kinematics)] struct in a Rust file
        (a catalog robot: robots/src/ur5.rs); `urdf`/`file` paths resolve
        against the directory of the nearest Cargo.toml above it
    screwgen-expand <FILE.urdf> --base <LINK> --tip <LINK> [options]
        the serial chain of a URDF from link <base> to link <tip>
    screwgen-expand <FILE.toml> [options]
        a chain in the run-time evaluator's schema, as TOML

options (URDF and TOML):
    --name <NAME>      the struct's name (default: the file's name in UpperCamelCase)
    --scalar <f32|f64> the scalar type (default f64)
    --snap <X>         the snapping threshold (default 1e-9; 0 turns snapping off)
    --normalize-axes   divide axes whose norm is within 1e-3 of 1 by it (default: refuse them)
    -h, --help         this text";

struct Arguments {
    file: PathBuf,
    base: Option<String>,
    tip: Option<String>,
    name: Option<String>,
    scalar: Option<ScalarType>,
    snap: Option<f64>,
    normalize_axes: bool,
}

fn arguments() -> Result<Option<Arguments>, String> {
    let mut file = None;
    let mut parsed = Arguments {
        file: PathBuf::new(),
        base: None,
        tip: None,
        name: None,
        scalar: None,
        snap: None,
        normalize_axes: false,
    };
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let mut value = |option: &str| {
            args.next()
                .ok_or_else(|| format!("`{option}` needs a value"))
        };
        match arg.as_str() {
            "-h" | "--help" => return Ok(None),
            "--base" => parsed.base = Some(value("--base")?),
            "--tip" => parsed.tip = Some(value("--tip")?),
            "--name" => parsed.name = Some(value("--name")?),
            "--scalar" => {
                parsed.scalar = Some(match value("--scalar")?.as_str() {
                    "f32" => ScalarType::F32,
                    "f64" => ScalarType::F64,
                    other => return Err(format!("unknown scalar `{other}`; expected f32 or f64")),
                });
            }
            "--snap" => {
                let text = value("--snap")?;
                parsed.snap = Some(
                    text.parse()
                        .map_err(|_| format!("`--snap` needs a number, found `{text}`"))?,
                );
            }
            "--normalize-axes" => parsed.normalize_axes = true,
            option if option.starts_with('-') => return Err(format!("unknown option `{option}`")),
            path if file.is_none() => file = Some(PathBuf::from(path)),
            extra => return Err(format!("one file at a time; found a second, `{extra}`")),
        }
    }
    parsed.file = file.ok_or("no file given")?;
    Ok(Some(parsed))
}

fn main() -> ExitCode {
    let arguments = match arguments() {
        Ok(Some(arguments)) => arguments,
        Ok(None) => {
            print_out(&format!("{USAGE}\n"));
            return ExitCode::SUCCESS;
        }
        Err(message) => {
            eprintln!("error: {message}\n\n{USAGE}");
            return ExitCode::from(2);
        }
    };
    match run(&arguments) {
        Ok(code) => {
            print_out(&code);
            ExitCode::SUCCESS
        }
        Err(messages) => {
            for message in messages {
                eprintln!("error: {message}");
            }
            ExitCode::FAILURE
        }
    }
}

/// Writes to stdout; a closed pipe (`| head`) is not an error.
fn print_out(text: &str) {
    use std::io::Write as _;
    let _ = std::io::stdout().lock().write_all(text.as_bytes());
}

fn run(arguments: &Arguments) -> Result<String, Vec<String>> {
    let file = &arguments.file;
    let extension = file.extension().and_then(|e| e.to_str()).unwrap_or("");
    let builder = match extension {
        "rs" => {
            let options = [
                ("--base", arguments.base.is_some()),
                ("--tip", arguments.tip.is_some()),
                ("--name", arguments.name.is_some()),
                ("--scalar", arguments.scalar.is_some()),
                ("--snap", arguments.snap.is_some()),
                ("--normalize-axes", arguments.normalize_axes),
            ];
            if let Some((option, _)) = options.iter().find(|(_, given)| *given) {
                return Err(vec![format!(
                    "`{option}` is for URDF and TOML files; a Rust file's attributes say it"
                )]);
            }
            return expand_rust_file(file);
        }
        "urdf" | "xml" => match (&arguments.base, &arguments.tip) {
            (Some(base), Some(tip)) => Builder::from_urdf(file, base, tip),
            _ => {
                let links = std::fs::read_to_string(file)
                    .map(|text| screwgen_urdf::links_hint(&text))
                    .unwrap_or_default();
                return Err(vec![format!(
                    "a URDF needs `--base <LINK>` and `--tip <LINK>`{links}"
                )]);
            }
        },
        "toml" => {
            if arguments.base.is_some() || arguments.tip.is_some() {
                return Err(vec![
                    "`--base` and `--tip` name links of a URDF; a TOML chain has none".into(),
                ]);
            }
            Builder::from_toml(file)
        }
        _ => {
            return Err(vec![format!(
                "`{}`: expected a .rs, .urdf or .toml file",
                file.display()
            )])
        }
    };
    let mut builder = builder.emit_rerun_if_changed(false);
    if let Some(name) = &arguments.name {
        builder = builder.struct_name(name);
    }
    if let Some(scalar) = arguments.scalar {
        builder = builder.scalar(scalar);
    }
    if let Some(snap) = arguments.snap {
        builder = builder.snap(snap);
    }
    builder = builder.normalize_axes(arguments.normalize_axes);
    builder
        .generate()
        .map_err(|error| error.messages().to_vec())
}

/// Whether `attrs` hold `#[derive(.., Kinematics, ..)]`.
fn derives_kinematics(attrs: &[syn::Attribute]) -> bool {
    attrs
        .iter()
        .filter(|attr| attr.path().is_ident("derive"))
        .any(|attr| {
            let mut found = false;
            let _ = attr.parse_nested_meta(|meta| {
                found |= meta
                    .path
                    .segments
                    .last()
                    .is_some_and(|s| s.ident == "Kinematics");
                Ok(())
            });
            found
        })
}

/// The items that derive `Kinematics`, in inline modules too.
fn derive_inputs(items: &[syn::Item], found: &mut Vec<syn::DeriveInput>) {
    for item in items {
        let attrs = match item {
            syn::Item::Struct(item) => &item.attrs,
            syn::Item::Enum(item) => &item.attrs,
            syn::Item::Union(item) => &item.attrs,
            syn::Item::Mod(module) => {
                if let Some((_, items)) = &module.content {
                    derive_inputs(items, found);
                }
                continue;
            }
            _ => continue,
        };
        if derives_kinematics(attrs) {
            if let Ok(input) = syn::parse2(item.to_token_stream()) {
                found.push(input);
            }
        }
    }
}

fn expand_rust_file(path: &Path) -> Result<String, Vec<String>> {
    let text = std::fs::read_to_string(path)
        .map_err(|error| vec![format!("cannot read `{}`: {error}", path.display())])?;
    let file = syn::parse_file(&text)
        .map_err(|error| vec![format!("`{}` is not valid Rust: {error}", path.display())])?;
    let mut inputs = Vec::new();
    derive_inputs(&file.items, &mut inputs);
    if inputs.is_empty() {
        return Err(vec![format!(
            "`{}` has no #[derive(Kinematics)] struct",
            path.display()
        )]);
    }
    let absolute = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    let manifest_dir = absolute
        .ancestors()
        .skip(1)
        .find(|dir| dir.join("Cargo.toml").is_file())
        .map_or_else(|| PathBuf::from("."), Path::to_path_buf);
    let mut out = String::new();
    let mut errors = Vec::new();
    for input in &inputs {
        match screwgen_codegen::try_derive(input, &manifest_dir) {
            Ok(tokens) => {
                let expanded: syn::File = syn::parse2(tokens).map_err(|error| {
                    vec![format!(
                        "internal error: the expansion does not parse: {error}"
                    )]
                })?;
                out.push_str(&format!(
                    "// #[derive(Kinematics)] on `{}` ({})\n\n{}\n",
                    input.ident,
                    path.display(),
                    screwgen_codegen::unparse(&expanded)
                ));
            }
            Err(found) => errors.extend(
                found
                    .errors
                    .into_iter()
                    .map(|error| format!("`{}`: {error}", input.ident)),
            ),
        }
    }
    if errors.is_empty() {
        Ok(out)
    } else {
        Err(errors)
    }
}
