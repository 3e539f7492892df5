//! Every committed fuzz corpus input (`fuzz/corpus/<target>/*`) through its
//! fuzz target's body, on stable Rust in the ordinary test run: the inputs
//! that found bugs (and the seeds) rerun with every `cargo test`, without
//! the nightly build of the fuzz targets. The bodies are the fuzz crate's
//! own (`fuzz/src/`, included here as a module), so a property a target
//! asserts is asserted here on the same input; coverage-guided fuzzing
//! itself is `.ci/fuzz` (see CONTRIBUTING.md, Fuzzing).

use std::path::{Path, PathBuf};

use arbitrary::{Arbitrary, Unstructured};

// `#[path]`: fuzz/ is a workspace of its own (cargo-fuzz, nightly), so its
// targets' bodies cannot be a dependency; the replay and the fuzzer read
// one file.
#[path = "../../../fuzz/src/lib.rs"]
mod targets;

fn fuzz_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../fuzz")
}

/// A fuzz target's name and its body on the raw input bytes.
type Replay = (&'static str, fn(&[u8]));

fn replays() -> Vec<Replay> {
    vec![
        ("attribute", targets::attribute::run),
        ("attribute_structured", |bytes| {
            structured(bytes, targets::attribute_structured::run)
        }),
        ("urdf", targets::urdf::run),
        ("urdf_tree", targets::urdf_tree::run),
        ("toml_chain", targets::toml_chain::run),
        ("toml_tree", targets::toml_tree::run),
        ("poe_serde", targets::poe_serde::run),
        ("svd", targets::svd::run),
        ("solve", |bytes| structured(bytes, targets::solve::run)),
        ("ik", |bytes| structured(bytes, targets::ik::run)),
    ]
}

/// A structured target's input as `libfuzzer_sys::fuzz_target!` decodes it
/// (too short for the type's size hint: skipped; then
/// `arbitrary_take_rest`, a decoding error skipped).
fn structured<T: for<'a> Arbitrary<'a>>(bytes: &[u8], run: fn(T)) {
    if bytes.len() < T::size_hint(0).0 {
        return;
    }
    if let Ok(input) = T::arbitrary_take_rest(Unstructured::new(bytes)) {
        run(input);
    }
}

/// The files of a directory, sorted (none if it does not exist).
fn files(dir: &Path) -> Vec<PathBuf> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut files: Vec<PathBuf> = entries
        .map(|entry| entry.expect("a directory entry").path())
        .filter(|path| path.is_file())
        .collect();
    files.sort();
    files
}

#[test]
fn every_corpus_input_passes_its_target() {
    let mut replayed = 0;
    for (target, run) in replays() {
        for path in files(&fuzz_dir().join("corpus").join(target)) {
            let bytes = std::fs::read(&path).expect("a corpus file");
            // The file that fails is named before the panic's message.
            eprintln!("{target}: {}", path.display());
            run(&bytes);
            replayed += 1;
        }
    }
    // The committed corpus (80 files at the time of writing) was found.
    assert!(replayed >= 50, "only {replayed} corpus inputs replayed");
}

/// A new target or a new corpus directory needs a line in `replays`.
#[test]
fn every_target_and_corpus_is_replayed() {
    let names: Vec<&str> = replays().iter().map(|(name, _)| *name).collect();
    let manifest = std::fs::read_to_string(fuzz_dir().join("Cargo.toml")).expect("fuzz/Cargo.toml");
    let bins: Vec<&str> = manifest
        .split("[[bin]]")
        .skip(1)
        .map(|bin| {
            bin.lines()
                .find_map(|line| line.strip_prefix("name = \""))
                .and_then(|rest| rest.strip_suffix('"'))
                .expect("a [[bin]] with a name")
        })
        .collect();
    assert_eq!(
        bins.len(),
        names.len(),
        "fuzz targets {bins:?}, replayed {names:?}"
    );
    for bin in &bins {
        assert!(names.contains(bin), "fuzz target {bin} has no replay");
    }
    for dir in std::fs::read_dir(fuzz_dir().join("corpus")).expect("fuzz/corpus") {
        let name = dir.expect("a corpus directory").file_name();
        let name = name.to_str().expect("a UTF-8 name");
        assert!(names.contains(&name), "fuzz/corpus/{name} is not replayed");
    }
}
