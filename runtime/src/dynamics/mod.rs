//! The dynamics layer: what moving a chain costs. The [`Dynamics`] trait
//! (inverse dynamics by recursive Newton–Euler, the mass matrix, gravity
//! and bias torques, forward dynamics) and its error.
//!
//! Imports from `scalar`, `geometry` and `chain`, never from `analysis`.

pub(crate) mod error;
pub(crate) mod traits;
