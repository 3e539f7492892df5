//! Nothing: the crate exists for its ui test (`tests/ui.rs`), so that
//! trybuild's build of the cases compiles screwgen and nothing else.
