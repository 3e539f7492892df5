//! Empty: the crate is its benchmark, `benches/analytic_ik.rs`.
