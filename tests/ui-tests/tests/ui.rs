//! Compile errors of bad chains, pinned with their `.stderr` (the cases that
//! must compile are tests/pass.rs: with no `pass` case, trybuild checks the
//! cases with one `cargo check` of them all, and checks its dependencies
//! rather than building them).
//! Regenerate the snapshots with `TRYBUILD=overwrite cargo test -p screwgen-ui-tests --test ui`.

use std::path::Path;

/// The description files that the `ui/file` tests name, copied to where
/// their paths resolve: trybuild compiles each test as a binary of a crate it
/// writes in `<target>/tests/trybuild/screwgen-ui-tests`, which is therefore the
/// tests' `CARGO_MANIFEST_DIR`.
fn copy_fixtures() {
    let target = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .parent()
        .expect("CARGO_TARGET_TMPDIR is <target>/tmp");
    let destination = target.join("tests/trybuild/screwgen-ui-tests/fixtures");
    std::fs::create_dir_all(&destination).expect("create the fixtures directory");
    let source = Path::new(env!("CARGO_MANIFEST_DIR")).join("ui/fixtures");
    for entry in std::fs::read_dir(source).expect("ui/fixtures") {
        let path = entry.expect("a fixture").path();
        let name = path.file_name().expect("a file name");
        std::fs::copy(&path, destination.join(name)).expect("copy a fixture");
    }
}

#[test]
fn ui() {
    copy_fixtures();
    let t = trybuild::TestCases::new();
    t.compile_fail("ui/*/*.rs");
}
