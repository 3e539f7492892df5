//! The integration tests, one module a former test file, in one binary:
//! each integration test binary links the whole dependency graph and
//! instantiates its generics again, so one binary for the lot builds and
//! links once, and `build.rs`'s random chains are compiled once for the two
//! modules that test them (see CONTRIBUTING.md, CI). Run one module with
//! `cargo test -p screwgen-tests --test suite random_chains::`.
//!
//! A new test file goes here as a module (`mod name;` below, in
//! alphabetical order); only one that needs a binary of its own (a global
//! allocator, say) stands on its own in `tests/tests/`.

/// The seeded random chains of `build.rs` (`RandomChain0` ..., and
/// `for_each_random_chain!`), first: the modules below use its macro.
#[macro_use]
#[allow(dead_code)] // a chain of constants reads neither field
mod random {
    use screwgen::nalgebra::{Matrix3, Vector3};
    use screwgen::{Joint, Kinematics, PoeChain, Se3};
    include!(concat!(env!("OUT_DIR"), "/random_chains.rs"));
}

mod analytic_ik;
mod attribute_trees;
mod build_rs_generation;
mod catalog_dh;
mod dh;
mod fuzz_corpus;
mod generated_dynamics;
mod generated_regressor;
mod generated_tree_dynamics;
mod generated_trees;
mod jacobian_derivatives;
mod jacobians;
mod modern_robotics;
mod msrv;
mod non_finite_angles;
mod normalize_axes;
mod planar_smoke;
mod random_chains;
mod regressor;
mod runtime_dynamics;
mod toml_dynamics;
mod trees;
mod velocity_effort_limits;
