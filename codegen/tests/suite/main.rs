//! The generator's integration tests, one module a former test file, in one
//! binary (one build and link instead of one each; see CONTRIBUTING.md, CI).
//! Run one module with `cargo test -p screwgen-codegen --test suite messages::`.

mod expand_command;
mod expansion_snapshots;
mod file_chains;
mod flat_bodies;
mod messages;
mod modules;
mod symbolic_against_matrices;
