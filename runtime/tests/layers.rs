//! The runtime's layers hold: every `crate::` path in `src/<layer>/` names a
//! module of its own layer or of one below it (scalar < geometry < chain <
//! dynamics < analysis < batch < io), never an item through the crate
//! root's re-exports. `chain` has rooms of its own (`serial`, `tree`,
//! `lanes`); batches and input/output (serde, URDF) sit on top, so that
//! nothing below depends on them.

use std::fs;
use std::path::Path;

const LAYERS: [&str; 7] = [
    "scalar", "geometry", "chain", "dynamics", "analysis", "batch", "io",
];

/// The `crate::` paths of a file's code (comments and docs skipped), with
/// their line numbers.
fn crate_paths(source: &str) -> Vec<(usize, String)> {
    let mut paths = Vec::new();
    for (number, line) in source.lines().enumerate() {
        let code = line.split("//").next().unwrap_or("");
        let mut rest = code;
        while let Some(start) = rest.find("crate::") {
            let path: String = rest[start + "crate::".len()..]
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_' || *c == ':' || *c == '{')
                .collect();
            paths.push((number + 1, path));
            rest = &rest[start + "crate::".len()..];
        }
    }
    paths
}

fn files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for entry in fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

#[test]
fn no_module_imports_from_a_layer_above_its_own() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut violations = Vec::new();
    let mut checked = 0;
    for (rank, layer) in LAYERS.iter().enumerate() {
        let mut sources = Vec::new();
        files(&src.join(layer), &mut sources);
        assert!(!sources.is_empty(), "no files in src/{layer}");
        for file in sources {
            let text = fs::read_to_string(&file).unwrap();
            for (line, path) in crate_paths(&text) {
                checked += 1;
                let head = path.split("::").next().unwrap_or("");
                let allowed = match LAYERS.iter().position(|l| *l == head) {
                    Some(target) => target <= rank,
                    None => head == "test_util",
                };
                if !allowed {
                    violations.push(format!("{}:{line}: crate::{path}", file.display()));
                }
            }
        }
    }
    assert!(
        checked > 50,
        "only {checked} paths found: is the scan broken?"
    );
    assert!(violations.is_empty(), "{}", violations.join("\n"));
}

#[test]
fn the_scan_sees_upward_and_root_imports() {
    let source =
        "use crate::analysis::svd::JacobianSvd;\nuse crate::{Real, Se3};\n// use crate::hidden;\n";
    let paths: Vec<String> = crate_paths(source).into_iter().map(|(_, p)| p).collect();
    assert_eq!(paths, ["analysis::svd::JacobianSvd", "{Real"]);
}
