//! The catalog's integration tests, one module a former test file, in one
//! binary: each integration test binary links the whole dependency graph
//! and instantiates its generics again, so one binary for the lot builds
//! and links once (see CONTRIBUTING.md, CI). Run one module with
//! `cargo test -p screwgen-robots --test suite batch::`.
//!
//! A new test file goes here as a module (`mod name;` below, in
//! alphabetical order); only one that needs a binary of its own (a global
//! allocator, say) stands on its own in `robots/tests/`.

// `#[path]`: helpers over screwgen's types shared by one package's test,
// bench and example (targets of one package share no module otherwise);
// the test kit, which the runtime's own tests use, depends on no screwgen.
#[path = "../support/lanes.rs"]
mod lanes;

mod analysis;
mod analytic_ik;
mod analytic_ik_general;
mod analytic_ik_search;
mod batch;
mod baxter;
mod description_files;
mod dyn_ik;
mod dyn_runtime;
mod g1_tree;
mod generated_dynamics;
mod generated_tree_dynamics;
mod link_frames;
mod one_configuration;
mod pinocchio_dynamics;
mod regressor;
mod toml_tree;
mod urdf_catalog;
mod urdf_runtime;
