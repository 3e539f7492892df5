//! The declared MSRV (`rust-version` of the workspace) against what the
//! locked dependencies of the published crates declare: none may need a newer
//! Rust than we promise. (The compiler here is newer; clippy's default-on
//! `incompatible_msrv` lint checks our own use of std against the same
//! `rust-version`.) Raising a dependency past our MSRV fails this test.

use std::process::Command;

use serde_json::Value;

const PUBLISHED: [&str; 4] = [
    "screwgen",
    "screwgen-codegen",
    "screwgen-macros",
    "screwgen-robots",
];

/// `"1.89"` or `"1.89.0"` as (major, minor, patch).
fn version(text: &str) -> (u64, u64, u64) {
    let mut parts = text.split('.').map(|part| part.parse::<u64>().unwrap());
    let major = parts.next().unwrap();
    (major, parts.next().unwrap_or(0), parts.next().unwrap_or(0))
}

#[test]
fn no_dependency_of_a_published_crate_needs_a_newer_rust_than_the_declared_msrv() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../Cargo.toml");
    let output = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
        .args([
            "metadata",
            "--format-version",
            "1",
            "--all-features",
            "--locked",
        ])
        .args(["--manifest-path", root])
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let metadata: Value = serde_json::from_slice(&output.stdout).unwrap();
    let packages = metadata["packages"].as_array().unwrap();
    let package = |id: &str| packages.iter().find(|p| p["id"] == id).unwrap();

    let declared = packages
        .iter()
        .find(|p| p["name"] == "screwgen" && p["source"].is_null())
        .and_then(|p| p["rust_version"].as_str())
        .map(version)
        .unwrap();

    // Normal and build dependencies (what a user compiles), all features, on
    // every platform, from the published crates down.
    let nodes = metadata["resolve"]["nodes"].as_array().unwrap();
    let mut stack: Vec<String> = packages
        .iter()
        .filter(|p| PUBLISHED.contains(&p["name"].as_str().unwrap()) && p["source"].is_null())
        .map(|p| p["id"].as_str().unwrap().to_string())
        .collect();
    assert_eq!(stack.len(), PUBLISHED.len());
    let mut seen = std::collections::BTreeSet::new();
    while let Some(id) = stack.pop() {
        if !seen.insert(id.clone()) {
            continue;
        }
        let node = nodes.iter().find(|n| n["id"] == id.as_str()).unwrap();
        for dep in node["deps"].as_array().unwrap() {
            let used = dep["dep_kinds"]
                .as_array()
                .unwrap()
                .iter()
                .any(|kind| kind["kind"] != "dev");
            if used {
                stack.push(dep["pkg"].as_str().unwrap().to_string());
            }
        }
    }

    let mut too_new = Vec::new();
    let mut checked = Vec::new();
    for id in &seen {
        let p = package(id);
        if let Some(needed) = p["rust_version"].as_str() {
            checked.push(p["name"].as_str().unwrap().to_string());
            if version(needed) > declared {
                too_new.push(format!("{} {} needs {needed}", p["name"], p["version"]));
            }
        }
    }
    assert!(
        too_new.is_empty(),
        "declared MSRV {declared:?}, but {too_new:?}"
    );
    // Not vacuous: nalgebra (which sets the floor) declares its rust-version.
    assert!(checked.iter().any(|name| name == "nalgebra"), "{checked:?}");
}
