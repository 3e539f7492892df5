//! The fuzz targets' bodies, one module a target: each
//! `fuzz_targets/<name>.rs` is a `fuzz_target!` calling `<name>::run`, and
//! the main workspace's `cargo test` replays every committed corpus input
//! (`corpus/<name>/`) through the same functions
//! (`tests/tests/suite/fuzz_corpus.rs` includes this file as a module), so
//! the inputs that found bugs rerun on stable Rust with every test run.
//! Paths inside resolve from either crate (`super::`, `../tests/ui`).

pub mod attribute;
pub mod attribute_structured;
mod common;
mod file_chain;
pub mod ik;
pub mod poe_serde;
pub mod solve;
pub mod svd;
pub mod toml_chain;
pub mod toml_tree;
pub mod urdf;
pub mod urdf_tree;
